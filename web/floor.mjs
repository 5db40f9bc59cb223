// The browser's own floor under the lab's first frame: a page of one script that draws one
// point with WebGL2 and reads it back, loaded in a freshly launched headless Chromium with the
// e2e's flags, exactly as `web/marks.mjs` loads the lab. No app, no wasm: what is left is
// the browser starting its GPU process and SwiftShader, and (when asked) the answer to
// `navigator.gpu.requestAdapter()`, which the lab must wait for before it picks WebGL2.
//   node web/floor.mjs [--runs 5] [--backend webgl2|webgpu]
// Prints, for each way of asking, the median time since navigation (ms) of each step, and
// the range over the runs.
import http from 'node:http';
import { chromium } from 'playwright-core';
import { chromiumFlags, median, parseArgs } from './probe-common.mjs';

const args = parseArgs(process.argv.slice(2));
const runs = Number(args.runs ?? 5);
const flags = chromiumFlags(args.backend ?? 'webgl2');

// ?adapter=1 asks for a WebGPU adapter first (as the lab's index.html does); &wait=1 waits for
// the answer before creating the WebGL2 context (as the lab must, to choose its backend).
const PAGE = `<!doctype html><html><body><canvas id="c" width="1440" height="900"></canvas><script>
const q = new URLSearchParams(location.search);
window.floor = null;
(async () => {
  const t = { script: performance.now() };
  let answer = Promise.resolve(false);
  if (q.get('adapter') === '1' && navigator.gpu) answer = navigator.gpu.requestAdapter().then((a) => a !== null, () => false);
  if (q.get('wait') === '1') { t.adapter = await answer; t['adapter answered'] = performance.now(); }
  const gl = document.getElementById('c').getContext('webgl2');
  t['webgl2 context'] = performance.now();
  const shader = (type, text) => { const s = gl.createShader(type); gl.shaderSource(s, text); gl.compileShader(s); return s; };
  const program = gl.createProgram();
  gl.attachShader(program, shader(gl.VERTEX_SHADER, '#version 300 es\\nvoid main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); gl_PointSize = 4.0; }'));
  gl.attachShader(program, shader(gl.FRAGMENT_SHADER, '#version 300 es\\nprecision mediump float; out vec4 o; void main() { o = vec4(1.0); }'));
  gl.linkProgram(program);
  gl.useProgram(program);
  gl.clearColor(0.1, 0.1, 0.1, 1.0);
  gl.clear(gl.COLOR_BUFFER_BIT);
  gl.drawArrays(gl.POINTS, 0, 1);
  const pixel = new Uint8Array(4);
  gl.readPixels(720, 450, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  t['first pixels read'] = performance.now();
  t.drawn = pixel[0] === 255;
  if (t['adapter answered'] === undefined && q.get('adapter') === '1') {
    t.adapter = await answer;
    t['adapter answered'] = performance.now();
  }
  window.floor = t;
})();
</script></body></html>`;

const server = http.createServer((req, res) => {
  res.writeHead(200, { 'content-type': 'text/html; charset=utf-8', 'cache-control': 'no-store' });
  res.end(PAGE);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const base = `http://127.0.0.1:${server.address().port}/`;

const WAYS = [
  ['WebGL2 only (no WebGPU question)', '?adapter=0'],
  ['WebGPU asked, not waited for', '?adapter=1&wait=0'],
  ['WebGPU asked and waited for, then WebGL2 (the lab)', '?adapter=1&wait=1'],
];
try {
  for (const [name, query] of WAYS) {
    const all = {};
    let adapters = 0, drawn = 0;
    for (let run = 0; run < runs; run += 1) {
      const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true, args: flags });
      try {
        const page = await (await browser.newContext({ viewport: { width: 1440, height: 900 } })).newPage();
        await page.goto(base + query, { waitUntil: 'load' });
        await page.waitForFunction(() => window.floor !== null, null, { timeout: 30000, polling: 10 });
        const t = await page.evaluate(() => window.floor);
        adapters += t.adapter === true ? 1 : 0;
        drawn += t.drawn ? 1 : 0;
        for (const [k, v] of Object.entries(t)) if (typeof v === 'number') (all[k] ??= []).push(v);
      } finally {
        await browser.close();
      }
    }
    console.log(`${name}: the point drawn in ${drawn} of ${runs} runs${query.includes('adapter=1') ? `, an adapter in ${adapters}` : ''}`);
    for (const [k, v] of Object.entries(all).sort((a, b) => median(a[1]) - median(b[1]))) {
      console.log(`${median(v).toFixed(0).padStart(6)} ms  (${Math.min(...v).toFixed(0)}–${Math.max(...v).toFixed(0)})  ${k}`);
    }
  }
} finally {
  server.close();
}
