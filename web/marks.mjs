// Where the time goes between navigation and the first rendered frame: the page's performance
// marks (web/loader.js, src/web/mod.rs) and the wasm's fetch, over several fresh page loads.
//   node web/marks.mjs --base http://127.0.0.1:PORT [--runs 5] [--backend webgl2|webgpu] [--profile 40]
// Prints each mark's time since navigation (ms), the median over the runs. With --profile N,
// the first run is also sampled by the browser's profiler and the N functions with the most
// time (inclusive: the function and what it called) are printed. The shipped wasm has no
// function names; for a profile with names serve a copy of dist/ with the module bindgen'd
// from target/wasm32-unknown-unknown/wasm-release/fluxgate-lab.wasm without
// --remove-name-section (docs/budgets.md, "Where the first frame's time goes").
import { chromium } from 'playwright-core';
import { chromiumFlags, median, parseArgs, printProfile } from './probe-common.mjs';

const args = parseArgs(process.argv.slice(2));
const base = (args.base ?? 'http://127.0.0.1:8080').replace(/\/$/, '');
const runs = Number(args.runs ?? 5);
const flags = chromiumFlags(args.backend ?? 'webgl2');

const all = {};
for (let run = 0; run < runs; run += 1) {
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true, args: flags });
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 }, colorScheme: 'dark' });
  const page = await context.newPage();
  const profiling = run === 0 && Number(args.profile ?? 0) > 0;
  let cdp;
  if (profiling) {
    cdp = await context.newCDPSession(page);
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
    await cdp.send('Profiler.start');
  }
  await page.goto(`${base}/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.fluxgateLab && window.fluxgateLab.firstFrameMs() !== null, null, { timeout: 30000, polling: 20 });
  if (profiling) {
    printProfile((await cdp.send('Profiler.stop')).profile, {
      top: Number(args.profile), title: "the first run's profile", digits: 0,
    });
  }
  const times = await page.evaluate(() => {
    const out = {};
    for (const m of performance.getEntriesByType('mark')) out[m.name] = m.startTime;
    for (const r of performance.getEntriesByType('resource')) {
      if (r.name.endsWith('.wasm')) { out['wasm fetch start'] = r.fetchStart; out['wasm fetch end'] = r.responseEnd; }
    }
    const nav = performance.getEntriesByType('navigation')[0];
    out['dom content loaded'] = nav.domContentLoadedEventEnd;
    out.firstFrameMs = window.fluxgateLab.firstFrameMs();
    return out;
  });
  for (const [k, v] of Object.entries(times)) (all[k] ??= []).push(v);
  await browser.close();
}
const rows = Object.entries(all).map(([k, v]) => [k, median(v), Math.min(...v), Math.max(...v)]).sort((a, b) => a[1] - b[1]);
for (const [k, m, lo, hi] of rows) console.log(`${m.toFixed(0).padStart(6)} ms  (${lo.toFixed(0)}–${hi.toFixed(0)})  ${k}`);
