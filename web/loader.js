// Loads Fluxgate Lab's wasm and starts it; says so in words when it cannot.

// window.fluxgateWebGpu, the early WebGPU question, is asked by index.html's first script.
const status = document.getElementById('fluxgate_status');
function fail(text) {
  status.textContent = text;
  status.className = 'error';
  status.hidden = false;
}
// The wasm is built with WebAssembly SIMD (.cargo/config.toml: egui's glyph rasterizer is
// 0.22 MB gzipped smaller with it). A module of one SIMD function (`i8x16.splat`,
// `i8x16.popcnt`) validates in every browser that has it: Chrome 91, Firefox 89, Safari 16.4.
const SIMD_PROBE = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0,
  10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]);
if (typeof WebAssembly !== 'object') {
  fail('Fluxgate Lab needs WebAssembly, which this browser does not offer.');
} else if (!WebAssembly.validate(SIMD_PROBE)) {
  fail('Fluxgate Lab needs WebAssembly SIMD, which this browser does not offer '
    + '(Chrome and Edge 91, Firefox 89, Safari 16.4 and newer have it).');
} else {
  try {
    // `./run.sh` writes fluxgate_lab.js and fluxgate_lab_bg.wasm next to this page.
    performance.mark('fluxgate:loader');
    const glue = await import('./fluxgate_lab.js');
    performance.mark('fluxgate:glue');
    await glue.default();
    performance.mark('fluxgate:wasm-started');
  } catch (e) {
    fail('Fluxgate Lab could not be loaded: ' + e + '. Build it with ./run.sh and open the URL it prints.');
  }
  // A crash after start: say so instead of freezing silently.
  const watch = setInterval(() => {
    const lab = window.fluxgateLab;
    if (lab && lab.hasPanicked()) {
      clearInterval(watch);
      fail('Fluxgate Lab has crashed: ' + lab.panicMessage() + ' (details in the developer console).');
    }
  }, 1000);
}
