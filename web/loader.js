// Loads Fluxgate Lab's wasm and starts it; says so in words when it cannot.

// window.fluxgateWebGpu, the early WebGPU question, is asked by index.html's first script.
const status = document.getElementById('fluxgate_status');
function fail(text) {
  status.textContent = text;
  status.className = 'error';
  status.hidden = false;
}
if (typeof WebAssembly !== 'object') {
  fail('Fluxgate Lab needs WebAssembly, which this browser does not offer.');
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
