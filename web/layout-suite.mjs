// The lab on every screen it will be shown on: window sizes from a phone to a 1440p
// monitor (tablets both ways up among them), both themes, lecture mode, a 2× display, and colour-vision-deficiency renders.
// Called by e2e.mjs with its helpers; checks the rectangles the app reports through
// window.fluxgateLab.layout() (CSS pixels) and the pixels of the 3D view, and keeps a
// screenshot of each case in the artifacts directory.

import { dragAtDisplayRate } from './drag.mjs';

export const SIZES = [
  [360, 640], [412, 860], [600, 960], [768, 1024], [800, 1280], [1024, 640], [1024, 768], [1180, 820],
  [1280, 720], [1366, 768], [1440, 900], [2560, 1440],
];

// In egui points (CSS pixels over the zoom: lecture mode has fewer, larger points).
// Rounded: a zoom is an f32, so 1440 px at lecture zoom 1.2 is 1199.99995 points to f64.
const expectedArrangement = (points) => {
  const p = Math.round(points * 1e3) / 1e3;
  return p < 700 ? 'narrow' : p < 1200 ? 'medium' : 'wide';
};

function inside(inner, outer, slack = 1) {
  return inner.x >= outer.x - slack && inner.y >= outer.y - slack
    && inner.x + inner.width <= outer.x + outer.width + slack
    && inner.y + inner.height <= outer.y + outer.height + slack;
}

function overlapArea(a, b) {
  const w = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
  return w > 1 && h > 1 ? w * h : 0;
}

/// Checks one loaded page's layout against its window; returns the layout.
async function checkLayout(page, label, size, { check, pixelStats, frames }, shotPath) {
  await frames(page, 8);
  const layout = await page.evaluate(() => window.fluxgateLab.layout());
  const [width, height] = size;
  const windowRect = { x: 0, y: 0, width, height };
  const points = width / layout.zoom;
  check(`${label} arrangement is ${expectedArrangement(points)} (${points.toFixed(0)} points wide)`,
    layout.arrangement === expectedArrangement(points), layout.arrangement);
  const view = layout.view;
  check(`${label} the 3D view lies inside the window`, inside(view, windowRect), JSON.stringify(view));
  const share = (view.width * view.height) / (width * height);
  check(`${label} the 3D view has at least 15% of the window`, share >= 0.15, `${(share * 100).toFixed(0)}%`);
  const panels = [['toolbar', layout.toolbar], ['controls', layout.controls], ['readouts', layout.readouts]]
    .filter(([, r]) => r);
  const covering = panels.filter(([, r]) => overlapArea(r, view) > 0).map(([n]) => n);
  check(`${label} no panel covers the 3D view`, covering.length === 0, covering.join(', '));
  const outside = panels.filter(([, r]) => !inside(r, windowRect)).map(([n, r]) => `${n} ${JSON.stringify(r)}`);
  check(`${label} every panel lies inside the window`, outside.length === 0, outside.join('; '));
  const cut = Object.entries(layout.sliders)
    .filter(([, r]) => r.x < -1 || r.x + r.width > width + 1)
    .map(([k]) => k);
  check(`${label} no slider is cut off at the sides`, cut.length === 0, cut.join(', '));
  // A slider's rectangle includes its label: one reaching past the angles panel's edge is
  // clipped there, even inside the window.
  const controls = layout.controls;
  if (controls) {
    const past = Object.entries(layout.sliders)
      .filter(([, r]) => r.x < controls.x - 1 || r.x + r.width > controls.x + controls.width + 1)
      .map(([k, r]) => `${k} to ${(r.x + r.width).toFixed(0)}`);
    check(`${label} every slider and its label lie within the angles panel`, past.length === 0,
      `${past.join(', ')} (panel ${controls.x.toFixed(0)}–${(controls.x + controls.width).toFixed(0)})`);
    // Anything wider than the panel's scrolling area (a heading, a label) is clipped.
    const content = layout.controlsContent;
    check(`${label} nothing in the angles panel is wider than the panel`,
      content && content.width <= content.visibleWidth + 1,
      content ? `content ${content.width.toFixed(0)} px in ${content.visibleWidth.toFixed(0)} px` : 'not reported');
  }
  const shot = await page.screenshot({ path: shotPath });
  const region = { x: view.x / width, y: view.y / height, w: view.width / width, h: view.height / height };
  const stats = await pixelStats(page, shot, region);
  check(`${label} the 3D view has pixels`, stats.colours > 100, `${stats.colours} colours in the view`);
  return layout;
}

async function open(browser, size, hash, contextOptions = {}) {
  const context = await browser.newContext({ viewport: { width: size[0], height: size[1] }, ...contextOptions });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  return { context, page, errors };
}

export async function runLayouts({ chromium, executablePath, flags, base, artifacts, join, helpers }) {
  const { check, checkTiming, waitForApp } = helpers;
  console.log('\n== layouts: every size in both themes, lecture mode, 2× display, colour vision (WebGL2)');
  const browser = await chromium.launch({ executablePath, headless: true, args: flags });
  const figures = {};
  try {
    for (const size of SIZES) {
      for (const theme of ['dark', 'light']) {
        const label = `[layout ${size[0]}×${size[1]} ${theme}]`;
        const { context, page, errors } = await open(browser, size, '', { colorScheme: theme });
        // No theme in the address: the browser's preference decides.
        await page.goto(`${base}/`, { waitUntil: 'load' });
        await waitForApp(page);
        const layout = await checkLayout(page, label, size, helpers, join(artifacts, `layout-${size[0]}x${size[1]}-${theme}.png`));
        check(`${label} the theme follows the browser's preference`, layout.theme === theme, layout.theme);
        check(`${label} no console errors`, errors.length === 0, errors.slice(0, 3).join(' | '));
        await context.close();
      }
    }

    // Lecture mode enlarges text: the α slider's height, measured in CSS pixels.
    {
      const size = [1440, 900];
      const { context, page } = await open(browser, size, '', { colorScheme: 'dark' });
      await page.goto(`${base}/`, { waitUntil: 'load' });
      await waitForApp(page);
      const normal = await checkLayout(page, '[lecture off 1440×900]', size, helpers, join(artifacts, 'lecture-off.png'));
      await page.evaluate(() => { location.hash = 'lecture=1'; });
      await page.waitForFunction(() => window.fluxgateLab.layout().lecture === true, null, { timeout: 5000 });
      const lecture = await checkLayout(page, '[lecture on 1440×900]', size, helpers, join(artifacts, 'lecture-on.png'));
      const ratio = lecture.sliders.alpha.height / normal.sliders.alpha.height;
      // Lecture mode zooms as far as still leaves 1200 × 640 points, up to 1.5
      // (src/appearance.rs, issue 17 item 8): 1.2 at 1440×900, the wide arrangement kept.
      const want = Math.min(1.5, size[0] / 1200, size[1] / 640);
      check(`[lecture] text and controls are ${want.toFixed(2)}× larger, the wide arrangement kept`,
        ratio >= want - 0.05 && Math.abs(lecture.zoom - want) < 1e-3 && lecture.arrangement === 'wide',
        `slider height × ${ratio.toFixed(2)}, zoom ${lecture.zoom}, ${lecture.arrangement}`);
      const href = await page.evaluate(() => location.hash);
      check('[lecture] … and the address keeps it', href.includes('lecture=1'), href);
      await context.close();
    }

    // Colour vision: Chromium's own deficiency emulation over the default view, kept to look at.
    for (const theme of ['dark', 'light']) {
      const size = [1440, 900];
      const { context, page } = await open(browser, size, '', { colorScheme: theme });
      await page.goto(`${base}/#theme=${theme}`, { waitUntil: 'load' });
      await waitForApp(page);
      const cdp = await context.newCDPSession(page);
      for (const type of ['deuteranopia', 'protanopia']) {
        await cdp.send('Emulation.setEmulatedVisionDeficiency', { type });
        await helpers.frames(page, 4);
        await page.screenshot({ path: join(artifacts, `colour-vision-${theme}-${type}.png`) });
      }
      await cdp.send('Emulation.setEmulatedVisionDeficiency', { type: 'none' });
      await context.close();
    }
  } catch (e) {
    check('[layouts] suite ran to the end', false, String(e?.stack ?? e));
  } finally {
    await browser.close();
  }
  figures.firstFrameMsAt2x = await runHighDpi({ chromium, executablePath, flags, base, artifacts, join, helpers });
  return figures;
}

// A 2× display: Chromium told the screen has two device pixels per CSS pixel. The canvas is
// backed by device pixels, egui draws at 2 pixels per point, the layout is the 1440-wide one,
// and the 3D view's render target has one texel per device pixel (not upscaled).
async function runHighDpi({ chromium, executablePath, flags, base, artifacts, join, helpers }) {
  const { check, checkTiming, waitForApp } = helpers;
  const size = [1440, 900];
  const browser = await chromium.launch({ executablePath, headless: true, args: [...flags, '--force-device-scale-factor=2'] });
  let first = null;
  try {
    const { context, page, errors } = await open(browser, size, '', { colorScheme: 'dark' });
    await page.goto(`${base}/`, { waitUntil: 'load' });
    await waitForApp(page);
    first = await page.evaluate(() => window.fluxgateLab.firstFrameMs());
    const layout = await checkLayout(page, '[2× display 1440×900]', size, helpers, join(artifacts, 'layout-1440x900-2x.png'));
    const canvas = await page.evaluate(() => {
      const c = document.querySelector('canvas');
      return { width: c.width, css: c.getBoundingClientRect().width };
    });
    check('[2× display] the canvas is backed by two device pixels per CSS pixel', Math.abs(canvas.width - 2 * canvas.css) <= 2,
      `${canvas.width} px for ${canvas.css} CSS px`);
    check('[2× display] egui draws at 2 pixels per point', Math.abs(layout.pixelsPerPoint - 2) < 1e-6, `${layout.pixelsPerPoint}`);
    const texels = layout.viewTargetPx.width / layout.view.width;
    check('[2× display] the 3D view renders two texels per CSS pixel (not upscaled)', Math.abs(texels - 2) < 0.02,
      `${layout.viewTargetPx.width}×${layout.viewTargetPx.height} texels for ${layout.view.width.toFixed(0)} CSS px`);
    checkTiming('[2× display] first frame within 1500 ms', first <= 1500, `${first.toFixed(0)} ms`);
    // CPU per frame while the α slider is dragged at display rate (as the main suite does).
    // Here Chromium's devicePixelRatio (1) disagrees with the canvas (2): eframe's pointer
    // mapping then expects client positions scaled by inputScale (see fluxgateLab.layout()).
    const rail = layout.sliders.alpha;
    const k = layout.inputScale;
    const y = (rail.y + rail.height / 2) * k;
    const [x0, x1] = [(rail.x + 6) * k, (rail.x + 150 - 6) * k];
    await page.evaluate(() => window.fluxgateLab.clearFrameTimes());
    await dragAtDisplayRate(page, { x0, x1, y, steps: 120 });
    const moved = (await page.evaluate(() => window.fluxgateLab.frameTimes())).filter((f) => f.changed);
    const median = (xs) => { const v = [...xs].sort((a, b) => a - b); return v.length ? v[Math.floor((v.length - 1) / 2)] : NaN; };
    const cpu = median(moved.map((f) => f.total));
    const whole = median(moved.map((f) => f.eframePrevious).filter((x) => x !== null));
    checkTiming('[2× display] CPU per frame while dragging ≤ 4 ms (median)', moved.length >= 40 && cpu <= 4,
      `median ${cpu.toFixed(2)} ms over ${moved.length} frames; whole frame per eframe ${whole.toFixed(2)} ms`);
    check('[2× display] no console errors', errors.length === 0, errors.slice(0, 3).join(' | '));
    await context.close();
  } catch (e) {
    check('[2× display] suite ran to the end', false, String(e?.stack ?? e));
  } finally {
    await browser.close();
  }
  return first;
}

