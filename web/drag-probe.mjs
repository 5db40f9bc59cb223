// The app's CPU per frame while a slider is dragged, as the e2e's budget drag measures it, over
// several fresh browsers, and optionally where that time goes.
//   node web/drag-probe.mjs --base http://127.0.0.1:PORT [--runs 3] [--backend webgl2|webgpu]
//        [--address 'alpha=30&theta=60'] [--param alpha] [--steps 180] [--profile 40]
//        [--within FluxgateLab]
// Prints, per run and as the median over the runs, the median of the frames in which the
// parameter moved: the app's total and its parts (controls, readouts, view, glue). With
// --profile N the first run's drag is sampled by the browser's profiler and the N functions
// with the most time are printed, self and inclusive (with --within TEXT, only the samples
// with a function whose name contains TEXT on their stack, e.g. the app's own `ui`); the shipped wasm has no function names
// (serve a copy of dist/ bindgen'd with them, docs/budgets.md).
import { chromium } from 'playwright-core';
import { dragAtDisplayRate } from './drag.mjs';
import { chromiumFlags, median, parseArgs, printProfile } from './probe-common.mjs';

const args = parseArgs(process.argv.slice(2));
const base = (args.base ?? 'http://127.0.0.1:8080').replace(/\/$/, '');
const runs = Number(args.runs ?? 3);
const param = args.param ?? 'alpha';
const steps = Number(args.steps ?? 180);
const address = args.address ?? 'alpha=30&theta=60';
const top = Number(args.profile ?? 0);
const flags = chromiumFlags(args.backend ?? 'webgl2');
const PARTS = ['total', 'controls', 'readouts', 'view', 'glue'];

const perRun = [];
for (let run = 0; run < runs; run += 1) {
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true, args: flags });
  try {
    const context = await browser.newContext({ viewport: { width: 1440, height: 900 }, colorScheme: 'dark' });
    const page = await context.newPage();
    await page.goto(`${base}/#${address}`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.fluxgateLab && window.fluxgateLab.firstFrameMs() !== null, null, { timeout: 60000, polling: 50 });
    await page.waitForTimeout(500);
    const rect = await page.evaluate((p) => window.fluxgateLab.sliderRect(p), param);
    const y = rect.y + rect.height / 2;
    const x0 = rect.x + 6;
    const x1 = rect.x + 150 - 6; // the slider's rail is the widget's left 150 points
    let cdp;
    if (run === 0 && top > 0) {
      cdp = await context.newCDPSession(page);
      await cdp.send('Profiler.enable');
      await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
      await cdp.send('Profiler.start');
    }
    await page.evaluate(() => window.fluxgateLab.clearFrameTimes());
    await dragAtDisplayRate(page, { x0, x1, y, steps });
    if (cdp) {
      printProfile((await cdp.send('Profiler.stop')).profile, {
        top, title: "the first run's drag", tables: ['self', 'inclusive'], within: args.within,
      });
    }
    const moved = (await page.evaluate(() => window.fluxgateLab.frameTimes())).filter((f) => f.changed);
    const m = Object.fromEntries(PARTS.map((k) => [k, median(moved.map((f) => f[k]))]));
    perRun.push(m);
    console.log(`run ${run + 1}: ${moved.length} moved frames, ${PARTS.map((k) => `${k} ${m[k].toFixed(2)}`).join(', ')} ms`);
  } finally {
    await browser.close();
  }
}
console.log(`median over ${runs} runs: ${PARTS.map((k) => `${k} ${median(perRun.map((r) => r[k])).toFixed(2)}`).join(', ')} ms`);
