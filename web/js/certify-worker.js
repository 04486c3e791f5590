// w15.1's certificate of global optimality, off the main thread and out of
// the figures' bundle: the files module (pkg/springs_files, which the file
// worker loads too) rebuilds the Apartment at the figure's seed and
// settings, solves it and certifies it (ApartmentCertificate, Rust).
//
// In:  { id, seed, inject, lie, kernel, kernelParam, init }
// Out: { id, kind, text }   kind: certified | not-certified | not-certifiable | failed
import init, { ApartmentCertificate, last_panic } from '../pkg/springs_files.js';

let ready = null;

self.onmessage = async ({ data }) => {
  let answer;
  try {
    ready ??= init();
    await ready;
    const c = new ApartmentCertificate(data.seed, data.inject, data.lie, data.kernel, data.kernelParam, data.init);
    answer = { id: data.id, kind: c.kind, text: c.text };
    c.free();
  } catch (e) {
    // A trap leaves the instance dead: the page starts a new worker next time.
    answer = { id: data.id, kind: 'failed', text: `no certificate: ${last_panic() || e.message || String(e)}`, dead: true };
  }
  self.postMessage(answer);
};
