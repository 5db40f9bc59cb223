// The analysis panel in the browser (WebGL2): the (α, θ) map's figures against `fluxgate
// sweep` over the same grid, the frame rate while a slider is dragged with the map visible,
// how soon the 1° map is back after the drag, pixels in the sweep and the map, and a field
// calibration fitted across frames.

import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dragAtDisplayRate } from './drag.mjs';

const LAYOUT_KEYS = ['beta1', 'beta2', 'dbeta1', 'dbeta2', 'delta_x', 'delta_y', 'lambda', 'epsilon'];

/// worst |err_alpha|, rms and undefined count of `fluxgate sweep`'s CSV.
function sweepFigures(csv) {
  const lines = csv.trim().split('\n');
  const header = lines[0].split(',');
  const col = header.indexOf('err_alpha');
  let worst = 0, sum = 0, n = 0, undefinedCells = 0;
  for (const line of lines.slice(1)) {
    const cell = line.split(',')[col];
    if (cell === '') { undefinedCells += 1; continue; }
    const e = Number(cell);
    worst = Math.max(worst, Math.abs(e));
    sum += e * e;
    n += 1;
  }
  return { worst, rms: Math.sqrt(sum / n), undefinedCells, rows: lines.length - 1 };
}

export async function runAnalysis({ chromium, executablePath, flags, base, artifacts, join, fluxgate, helpers }) {
  const { check, checkTiming, waitForApp, frames, pixelStats } = helpers;
  console.log('\n== analysis: the sweep and the map (WebGL2)');
  const browser = await chromium.launch({ executablePath, headless: true, args: flags });
  const figures = {};
  try {
    const context = await browser.newContext({ viewport: { width: 1440, height: 900 }, colorScheme: 'dark' });
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    // A believed layout apart from the build, so the map has something to show.
    await page.goto(`${base}/#analysis=map&map_method=nominal&cal_dbeta1=0.5&phi=30`, { waitUntil: 'load' });
    await waitForApp(page);
    await page.waitForFunction(() => window.fluxgateLab.state().map !== null, null, { timeout: 10000, polling: 20 });
    const state = await page.evaluate(() => window.fluxgateLab.state());
    const map = state.map;
    check('[analysis] state().map reports the nominal map at full resolution',
      map.method === 'nominal' && Number.isFinite(map.worst_abs_alpha) && Number.isFinite(map.rms_alpha),
      JSON.stringify(map));

    // The same grid through the CLI.
    const dir = mkdtempSync(join(tmpdir(), 'fluxgate-e2e-'));
    const built = Object.fromEntries(LAYOUT_KEYS.map((k) => [k, state.params[k]]));
    writeFileSync(join(dir, 'built.json'), JSON.stringify(built));
    writeFileSync(join(dir, 'believed.json'), JSON.stringify(state.believed));
    let cli = null;
    try {
      const csv = execFileSync(fluxgate, [
        'sweep', '--layout', join(dir, 'believed.json'), '--built', join(dir, 'built.json'),
        '--method', 'nominal', '--alpha', '0.5:359.5:1', '--theta', '0.5:179.5:1',
        '--phi', String(state.params.phi), '--dip', String(state.params.dip),
      ], { encoding: 'utf8', maxBuffer: 64 << 20 });
      cli = sweepFigures(csv);
    } catch (e) {
      // exit 1 means some rows are undefined: the CSV is still on stdout.
      if (e.stdout) cli = sweepFigures(e.stdout);
      else check('[analysis] fluxgate sweep runs', false, String(e));
    }
    if (cli) {
      figures.mapCli = cli;
      check('[analysis] the map\'s worst |α error| equals fluxgate sweep\'s over the same grid, bit for bit',
        cli.rows === 64800 && cli.worst === map.worst_abs_alpha && cli.undefinedCells === map.undefined_cells,
        `lab ${map.worst_abs_alpha} (${map.undefined_cells} undefined), CLI ${cli.worst} (${cli.undefinedCells} undefined) over ${cli.rows} rows`);
      check('[analysis] … and its rms agrees to 1e-12',
        Math.abs(cli.rms - map.rms_alpha) <= 1e-12 * cli.rms, `lab ${map.rms_alpha}, CLI ${cli.rms}`);
    }
    // budget(): the same numbers as `fluxgate budget`, bit for bit.
    const tolerance = { dbeta1: 0.2, delta_x: 0.1, lambda: 0.05, noise_m: 0.001, noise_g: 0.0005 };
    writeFileSync(join(dir, 'tolerance.json'), JSON.stringify(tolerance));
    const fromPage = await page.evaluate((t) => window.fluxgateLab.budget({ tolerance: t, method: 'exact', samples: 20000, seed: 7, theta: [5, 175], dip: 65 }), tolerance);
    const cliCsv = execFileSync(fluxgate, ['budget', '--layout', join(dir, 'believed.json'), '--tolerance', join(dir, 'tolerance.json'),
      '--method', 'exact', '--samples', '20000', '--seed', '7', '--theta', '5:175', '--dip', '65'], { encoding: 'utf8' });
    const [head, ...rows] = cliCsv.trim().split('\n').map((l) => l.split(','));
    const mismatches = [];
    for (const row of rows) {
      const q = row[0];
      head.slice(1).forEach((col, i) => {
        const cli = row[i + 1] === '' ? null : Number(row[i + 1]);
        const lab = fromPage[q]?.[col] ?? null;
        if (cli !== lab) mismatches.push(`${q}.${col}: lab ${lab}, CLI ${cli}`);
      });
    }
    check('[analysis] budget() equals fluxgate budget\'s summary, every number', rows.length === 5 && mismatches.length === 0,
      mismatches.slice(0, 4).join('; ') || `alpha rms ${fromPage.alpha.rms}`);
    const rejected = await page.evaluate(() => window.fluxgateLab.budget({ tolerance: { dbeta: 1 } }).then(() => 'resolved', (e) => String(e)));
    check('[analysis] budget() rejects a bad tolerance with the file\'s message', rejected.includes('unknown key `dbeta`'), rejected);

    const mapShot = await page.screenshot({ path: join(artifacts, 'analysis-map.png') });
    const layout = await page.evaluate(() => window.fluxgateLab.layout());
    const r = layout.readouts;
    const mapStats = await pixelStats(page, mapShot, { x: r.x / 1440, y: r.y / 900, w: r.width / 1440, h: r.height / 900 });
    check('[analysis] the map has pixels', mapStats.colours > 100, `${mapStats.colours} colours in the panel`);

    // Drag α with the map visible: frames per second while dragging, and the 1° map's return.
    const rail = layout.sliders.alpha;
    const y = rail.y + rail.height / 2;
    await page.evaluate(() => window.fluxgateLab.clearFrameTimes());
    const t0 = await page.evaluate(() => performance.now());
    await dragAtDisplayRate(page, { x0: rail.x + 6, x1: rail.x + 150 - 6, y, steps: 120 });
    const released = await page.evaluate(() => performance.now());
    await page.waitForFunction(() => window.fluxgateLab.state().map !== null, null, { timeout: 10000, polling: 10 });
    const refined = await page.evaluate(() => performance.now());
    const times = await page.evaluate(() => window.fluxgateLab.frameTimes());
    const moved = times.filter((f) => f.changed);
    const fps = 120 / ((released - t0) / 1000);
    const sorted = moved.map((f) => f.total).sort((a, b) => a - b);
    const median = sorted.length ? sorted[Math.floor((sorted.length - 1) / 2)] : NaN;
    figures.mapDrag = { fps, medianCpuMs: median, refineMs: refined - released, frames: moved.length };
    // Drag φ with the map visible: the map depends on φ (α and θ only move its cross-hair), so
    // while the slider is held the 4° map of the new φ is computed at most 1 ms a frame, the
    // last whole map shown meanwhile (src/analysis/map.rs). The app's CPU per moved frame is
    // held to the same 4 ms median as without the map.
    const phiRail = layout.sliders.phi;
    const phiY = phiRail.y + phiRail.height / 2;
    await page.evaluate(() => window.fluxgateLab.clearFrameTimes());
    await dragAtDisplayRate(page, { x0: phiRail.x + 6, x1: phiRail.x + 150 - 6, y: phiY, steps: 120 });
    const phiReleased = await page.evaluate(() => performance.now());
    await page.waitForFunction(() => window.fluxgateLab.state().map !== null, null, { timeout: 10000, polling: 10 });
    const phiRefined = await page.evaluate(() => performance.now());
    const phiMoved = (await page.evaluate(() => window.fluxgateLab.frameTimes())).filter((f) => f.changed);
    const phiSorted = phiMoved.map((f) => f.total).sort((a, b) => a - b);
    const phiMedian = phiSorted.length ? phiSorted[Math.floor((phiSorted.length - 1) / 2)] : NaN;
    figures.mapPhiDrag = { medianCpuMs: phiMedian, refineMs: phiRefined - phiReleased, frames: phiMoved.length };
    checkTiming('[analysis] dragging φ with the map visible: app CPU per moved frame ≤ 4 ms median',
      phiMedian <= 4 && phiMoved.length >= 40,
      `median ${phiMedian.toFixed(2)} ms over ${phiMoved.length} frames; the 1° map back ${(phiRefined - phiReleased).toFixed(0)} ms after letting go`);
    // The same drag with the readouts tab instead of the map: what the display itself allows.
    await page.evaluate(() => { location.hash = 'analysis=readouts'; });
    await frames(page, 8);
    const b0 = await page.evaluate(() => performance.now());
    await dragAtDisplayRate(page, { x0: rail.x + 6, x1: rail.x + 150 - 6, y, steps: 120 });
    const b1 = await page.evaluate(() => performance.now());
    const baselineFps = 120 / ((b1 - b0) / 1000);
    figures.readoutsDrag = { fps: baselineFps };
    console.log(`  info [analysis] the same drag with the readouts tab instead: ${baselineFps.toFixed(1)} frames/s (the display's own rate)`);
    checkTiming('[analysis] dragging with the map visible stays at ≥ 30 frames/s',
      fps >= 30 && moved.length >= 40,
      `${fps.toFixed(1)} frames/s over the drag (${baselineFps.toFixed(1)} with the readouts tab); app CPU per moved frame median ${median.toFixed(2)} ms over ${moved.length} frames`);
    checkTiming('[analysis] the 1° map is back within 0.5 s of letting go', refined - released <= 500,
      `${(refined - released).toFixed(0)} ms`);

    // The sweep: curves drawn.
    await page.evaluate(() => { location.hash = 'analysis=sweep'; });
    await frames(page, 8);
    await frames(page, 8);
    const sweepShot = await page.screenshot({ path: join(artifacts, 'analysis-sweep.png') });
    const sweepStats = await pixelStats(page, sweepShot, { x: r.x / 1440, y: r.y / 900, w: r.width / 1440, h: r.height / 900 });
    check('[analysis] the sweep has pixels', sweepStats.colours > 40, `${sweepStats.colours} colours in the panel`);
    // Calibration: a 200-station field survey fitted in the page, a few iterations a frame, so
    // the page keeps drawing while it runs.
    await page.evaluate(() => { location.hash = 'analysis=calibration&calib_mode=field&calib_stations=200'; });
    await frames(page, 8);
    await page.evaluate(() => window.fluxgateLab.clearFrameTimes());
    const started = await page.evaluate(() => ({ t: performance.now(), why: window.fluxgateLab.calibrate() }));
    check('[analysis] calibrate() starts a fit', started.why === null, String(started.why));
    await page.waitForFunction(() => window.fluxgateLab.state().calibration?.running === false, null, { timeout: 30000, polling: 5 });
    const fitted = await page.evaluate(() => performance.now());
    const fit = (await page.evaluate(() => window.fluxgateLab.state())).calibration;
    const fitFrames = await page.evaluate(() => window.fluxgateLab.frameTimes());
    const longest = Math.max(...fitFrames.map((f) => f.total));
    figures.calibration = { ms: fitted - started.t, frames: fitFrames.length, longestFrameMs: longest, iterations: fit.iterations };
    check('[analysis] a 200-station field survey is fitted in the page over several frames',
      fit.error === null && fit.mode === 'field' && fit.stations === 200 && fit.iterations >= 2
        && fitFrames.length >= 2 && Number.isFinite(fit.parameters.scale_x?.estimate),
      JSON.stringify({ ...fit, parameters: Object.keys(fit.parameters).length, frames: fitFrames.length }));
    checkTiming('[analysis] … within 1 s, no frame of the app longer than 100 ms meanwhile',
      fitted - started.t <= 1000 && longest <= 100,
      `${(fitted - started.t).toFixed(0)} ms, ${fit.iterations} iterations over ${fitFrames.length} frames, longest ${longest.toFixed(1)} ms`);
    check('[analysis] no console errors', errors.length === 0, errors.slice(0, 3).join(' | '));
    await context.close();
  } catch (e) {
    check('[analysis] suite ran to the end', false, String(e?.stack ?? e));
  } finally {
    await browser.close();
  }
  return figures;
}
