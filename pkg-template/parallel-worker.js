// A worker thread of denoiseParallel (parallel.js): runs one segment's forward levels and,
// when asked, its inverse, on the SharedArrayBuffers the calling thread passes.
import { parentPort } from 'node:worker_threads';
import './node.js';
import { _SegmentLayout as SegmentLayout } from './gyrowave.js';

let job = null; // { layout, segment } between 'forward' and 'reconstruct'

function drop() {
  job?.segment?.free();
  job?.layout?.free();
  job = null;
}

parentPort.on('message', (m) => {
  try {
    let value = null;
    if (m.op === 'forward') {
      drop();
      const layout = SegmentLayout.create(m.n, m.options, m.parts);
      const segment = layout?.forward(m.part, new Float64Array(m.input, 0, m.n));
      if (segment) {
        segment.writeBands(layout, new Float64Array(m.bands, 0, m.n));
        job = { layout, segment, bands: m.bands, n: m.n, part: m.part };
      } else {
        layout?.free();
      }
      value = Boolean(segment);
    } else if (m.op === 'stats') {
      if (!job) throw new Error('gyrowave worker: stats without a segment');
      const bands = new Float64Array(job.bands, 0, job.n);
      value = Array.from(job.layout.statsBands(job.part), (scale) => [scale, ...job.layout.bandStats(scale, bands)]);
    } else if (m.op === 'reconstruct') {
      if (!job) throw new Error('gyrowave worker: reconstruct without a segment');
      const { layout, segment } = job;
      job = null;
      try {
        segment.reconstruct(layout, Float64Array.from(m.thresholds), new Float64Array(m.out));
      } finally {
        layout.free();
      }
    } else if (m.op === 'drop') {
      drop();
    } else {
      throw new Error(`gyrowave worker: unknown request ${m.op}`);
    }
    parentPort.postMessage({ id: m.id, ok: true, value });
  } catch (e) {
    drop();
    parentPort.postMessage({ id: m.id, ok: false, error: String(e?.message ?? e) });
  }
});
