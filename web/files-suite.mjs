// Files, links and the saved state in the browser: an old link opens as before; the last
// state comes back on a visit without an address; a layout file dropped onto the canvas
// shows up in the state (a broken one changes nothing and says why); the layout files and
// the CSV exports download, and each CSV is byte for byte what the `fluxgate` command its
// notice names prints, run on the downloaded layout files; a figure downloads as a PNG with
// pixels, whichever tab is shown; a calibration's stations and fitted layout download, and `fluxgate calibrate` on the
// stations prints that layout; the example survey is checked in the page and its QC table is
// what `fluxgate qc` prints; Export → Review report's HTML and JSON are what `fluxgate report`
// prints on the candidates' files downloaded with them; "reset everything" forgets it all.

import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { resolve } from 'node:path';

const LAYOUT_KEYS = ['beta1', 'beta2', 'dbeta1', 'dbeta2', 'delta_x', 'delta_y', 'lambda', 'epsilon'];

// Downloads are links the app clicks: record them instead of letting the browser save, and
// keep each Blob behind its URL (the page's CSP rightly lets no script fetch a blob: URL).
function recordDownloads() {
  window.__downloads = [];
  window.__blobs = {};
  const create = URL.createObjectURL;
  URL.createObjectURL = function kept(blob) {
    const url = create.call(URL, blob);
    window.__blobs[url] = blob;
    return url;
  };
  const click = HTMLAnchorElement.prototype.click;
  HTMLAnchorElement.prototype.click = function recorded() {
    if (this.download) {
      window.__downloads.push({ name: this.download, href: this.href });
      return undefined;
    }
    return click.call(this);
  };
}

async function download(page, what) {
  const before = await page.evaluate(() => window.__downloads.length);
  const refused = await page.evaluate((w) => window.fluxgateLab.export(w), what);
  if (refused !== null) return { refused };
  await page.waitForFunction((n) => window.__downloads.length > n, before, { timeout: 10000, polling: 20 });
  return page.evaluate(async (n) => {
    const d = window.__downloads[n];
    if (d.href.startsWith('data:')) return d;
    const text = await window.__blobs[d.href].text();
    return { ...d, text };
  }, before);
}

async function dropFile(page, name, text) {
  await page.evaluate(({ name, text }) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([text], name, { type: 'application/json' }));
    const canvas = document.getElementById('fluxgate_canvas');
    for (const type of ['dragenter', 'dragover', 'drop']) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: transfer, bubbles: true, cancelable: true }));
    }
  }, { name, text });
}

export async function runFiles({ chromium, executablePath, flags, backend, base, artifacts, join, fluxgate, helpers }) {
  const { check, waitForApp, frames, pixelStats } = helpers;
  const tag = `[files ${backend}]`;
  console.log(`\n== files, links and the saved state (${backend})`);
  const browser = await chromium.launch({ executablePath, headless: true, args: flags });
  try {
    const context = await browser.newContext({ viewport: { width: 1440, height: 900 }, colorScheme: 'dark' });
    await context.addInitScript(recordDownloads);
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });

    // A link from before the review panels: twelve angles, nothing else.
    const old = { alpha: 12.5, theta: 34, phi: 56, dip: -40, beta1: 20, beta2: -25, dbeta1: 0.5, dbeta2: 0, delta_x: 0.1, delta_y: 0, lambda: 0, epsilon: 0.3 };
    const oldHash = Object.entries(old).map(([k, v]) => `${k}=${v}`).join('&');
    await page.goto(`${base}/#${oldHash}`, { waitUntil: 'load' });
    await waitForApp(page);
    let state = await page.evaluate(() => window.fluxgateLab.state());
    const wrong = Object.entries(old).filter(([k, v]) => state.params[k] !== v);
    check(`${tag} an old link opens exactly as before`,
      wrong.length === 0 && state.messages.length === 0 && LAYOUT_KEYS.every((k) => state.believed[k] === old[k]),
      wrong.map(([k, v]) => `${k}: ${state.params[k]} ≠ ${v}`).join(', ') || 'twelve angles; the instrument believes the build');

    // Every analysis tab draws, on this backend too.
    for (const tab of ['rotations', 'sweep', 'map', 'budget', 'housing']) {
      await page.evaluate((t) => window.fluxgateLab.set({ analysis: t, walk: t === 'rotations' ? 1.5 : 'off' }), tab);
      await frames(page, 10);
      const r = (await page.evaluate(() => window.fluxgateLab.layout())).readouts;
      const shot = await page.screenshot();
      const stats = await pixelStats(page, shot, { x: r.x / 1440, y: r.y / 900, w: r.width / 1440, h: r.height / 900 });
      check(`${tag} the ${tab} tab has pixels`, stats.colours > 40, `${stats.colours} colours in the panel`);
    }
    await page.evaluate(() => window.fluxgateLab.set({ analysis: 'readouts', walk: 'off' }));

    // A walk-through link opens at that moment; a bad one is named and changes nothing.
    await page.evaluate(() => { location.hash = 'analysis=rotations&walk=2'; });
    await frames(page, 6);
    state = await page.evaluate(() => window.fluxgateLab.state());
    check(`${tag} a walk-through link opens at that step`, state.walk === 2 && state.messages.length === 0,
      `walk ${state.walk}; ${state.messages.join(' | ')}`);
    await page.evaluate(() => { location.hash = 'analysis=rotations&walk=9'; });
    await frames(page, 6);
    state = await page.evaluate(() => window.fluxgateLab.state());
    check(`${tag} a bad walk step is named and changes nothing`,
      state.walk === 2 && state.messages.some((m) => m.includes('`walk`') && m.includes('from 0 (R0) to 3 (Rb)')),
      state.messages.join(' | '));
    await page.screenshot({ path: join(artifacts, `walk-${backend}.png`) });
    await page.evaluate(() => window.fluxgateLab.set({ walk: 'off', analysis: 'readouts' }));

    // A tour link opens that step's state.
    await page.evaluate(() => { location.hash = 'tour=5'; });
    await frames(page, 6);
    state = await page.evaluate(() => window.fluxgateLab.state());
    check(`${tag} a tour link opens that step's state`,
      state.params.beta1 === 35 && state.params.dbeta1 === 1 && state.params.epsilon === 0.4,
      `beta1 ${state.params.beta1}, dbeta1 ${state.params.dbeta1}`);
    await page.evaluate(() => { location.hash = 'tour=off'; });
    await frames(page, 4);

    // English and Russian: lang=ru redraws every label in Cyrillic; a bad language is named.
    const heading = async () => {
      const c = (await page.evaluate(() => window.fluxgateLab.layout())).controls;
      return page.screenshot({ clip: { x: c.x, y: c.y, width: Math.min(c.width, 420), height: 140 } });
    };
    await page.evaluate(() => window.fluxgateLab.set({ lang: 'en' }));
    await frames(page, 6);
    const english = await heading();
    await page.evaluate(() => { location.hash = 'lang=ru'; });
    await frames(page, 8);
    state = await page.evaluate(() => window.fluxgateLab.state());
    const russian = await heading();
    const ruStats = await pixelStats(page, await page.screenshot(), { x: 0, y: 0.03, w: 0.3, h: 0.15 });
    await page.screenshot({ path: join(artifacts, `lang-ru-${backend}.png`) });
    check(`${tag} lang=ru renders the labels in Cyrillic`,
      state.lang === 'ru' && !english.equals(russian) && ruStats.colours > 20 && state.messages.length === 0,
      `lang ${state.lang}; heading pixels ${english.equals(russian) ? 'unchanged' : 'changed'}; ${ruStats.colours} colours; ${state.messages.join(' | ')}`);
    await page.evaluate(() => { location.hash = 'lang=fr'; });
    await frames(page, 6);
    state = await page.evaluate(() => window.fluxgateLab.state());
    check(`${tag} a bad language is named and changes nothing`,
      state.lang === 'ru' && state.messages.some((m) => m.includes('`lang`') && m.includes('en или ru')),
      `${state.lang}; ${state.messages.join(' | ')}`);
    await page.evaluate(() => window.fluxgateLab.set({ lang: 'en' }));
    await frames(page, 4);

    // The place on Earth: the dip that follows Prudhoe Bay is the one `fluxgate field` gives.
    await page.evaluate(() => window.fluxgateLab.set({ lat: 70.26, lon: -148.6, alt_km: 0, date: '2026-01-01', dip_from_place: 1 }));
    await frames(page, 6);
    state = await page.evaluate(() => window.fluxgateLab.state());
    const fieldCsv = execFileSync(resolve(fluxgate), ['field'], { input: 'lat,lon,alt_km,date\n70.26,-148.6,0,2026-01-01\n', encoding: 'utf8' });
    const cliDip = Number(fieldCsv.trim().split('\n')[1].split(',')[5]);
    check(`${tag} the dip at a named place is WMM2025's, as fluxgate field gives it`,
      state.params.dip === cliDip, `lab ${state.params.dip}, CLI ${cliDip}`);
    await page.evaluate(() => window.fluxgateLab.set({ dip_from_place: 0, dip: 70 }));
    // Back to the old link's state for what follows.
    await page.evaluate((h) => { location.hash = h; }, oldHash);
    await frames(page, 6);

    // The saved state: a visit without an address finds the last one.
    await page.evaluate(() => window.fluxgateLab.set({ alpha: 77, analysis: 'budget', tol_beta1: 0.3, budget_seed: 9, core_length: 40 }));
    await frames(page, 20);
    await page.goto(`${base}/`, { waitUntil: 'load' });
    await page.reload({ waitUntil: 'load' });
    await waitForApp(page);
    await frames(page, 4);
    state = await page.evaluate(() => window.fluxgateLab.state());
    const hash = await page.evaluate(() => location.hash);
    check(`${tag} a visit without an address brings the last state back`,
      state.params.alpha === 77 && state.params.beta1 === 20 && ['analysis=budget', 'tol_beta1=0.3', 'budget_seed=9', 'core_length=40'].every((k) => hash.includes(k)),
      `α ${state.params.alpha}, address ${hash.slice(0, 60)}… ${hash.includes('tol_beta1=0.3') ? '' : '(tol_beta1 missing)'}`);

    // Drop a layout file onto the canvas.
    const dropped = { beta1: 41.5, beta2: -33, dbeta1: 0.25, epsilon: -1.5 };
    await dropFile(page, 'sensor-7.json', JSON.stringify(dropped));
    await page.waitForFunction(() => window.fluxgateLab.state().params.beta1 === 41.5, null, { timeout: 5000, polling: 20 }).catch(() => {});
    state = await page.evaluate(() => window.fluxgateLab.state());
    check(`${tag} a dropped layout file becomes the layout as built`,
      LAYOUT_KEYS.every((k) => state.params[k] === (dropped[k] ?? 0)) && state.messages.some((m) => m.includes('sensor-7.json') && m.includes('as built')),
      `${LAYOUT_KEYS.map((k) => `${k} ${state.params[k]}`).join(', ')}; ${state.messages.join(' | ')}`);
    await dropFile(page, 'layout-believed.json', JSON.stringify({ beta1: 35, beta2: -35 }));
    await page.waitForFunction(() => window.fluxgateLab.state().believed.beta1 === 35, null, { timeout: 5000, polling: 20 }).catch(() => {});
    state = await page.evaluate(() => window.fluxgateLab.state());
    check(`${tag} a dropped file named *believed* becomes the believed layout`,
      state.believed.beta1 === 35 && state.believed.dbeta1 === 0 && state.params.beta1 === 41.5, JSON.stringify(state.believed));
    const before = JSON.stringify([state.params, state.believed]);
    await dropFile(page, 'broken.json', '{"beta1": 30, "gain": 2}');
    await page.waitForFunction(() => window.fluxgateLab.state().messages.some((m) => m.includes('broken.json')), null, { timeout: 5000, polling: 20 }).catch(() => {});
    state = await page.evaluate(() => window.fluxgateLab.state());
    check(`${tag} a foreign file changes nothing and says why`,
      JSON.stringify([state.params, state.believed]) === before && state.messages.some((m) => m.includes('broken.json') && m.includes('unknown key `gain`')),
      state.messages.join(' | '));

    // Layout files and CSVs: downloaded, and what `fluxgate` prints for the named command.
    const dir = mkdtempSync(join(tmpdir(), 'fluxgate-files-'));
    for (const target of ['built', 'believed']) {
      const file = await download(page, `layout:${target}`);
      if (file.refused) { check(`${tag} layout:${target} downloads`, false, file.refused); continue; }
      writeFileSync(join(dir, file.name), file.text);
      const parsed = JSON.parse(file.text);
      const expected = target === 'built' ? state.params : state.believed;
      check(`${tag} the ${target} layout downloads as ${file.name}, every key exact`,
        LAYOUT_KEYS.every((k) => parsed[k] === expected[k]), file.text.replace(/\s+/g, ' '));
    }
    // The budget's tolerance, which `fluxgate housing --tolerance` reads for the p95 column.
    const tolerance = await download(page, 'tolerance');
    if (tolerance.refused) check(`${tag} the tolerance downloads`, false, tolerance.refused);
    else writeFileSync(join(dir, tolerance.name), tolerance.text);
    await page.evaluate(() => window.fluxgateLab.set({ analysis: 'map', map_method: 'nominal', budget_samples: 2000 }));
    await page.waitForFunction(() => window.fluxgateLab.state().map !== null, null, { timeout: 15000, polling: 20 });
    for (const what of ['csv:map', 'csv:sweep:paper', 'csv:housing']) {
      const file = await download(page, what);
      if (file.refused) { check(`${tag} ${what} downloads`, false, file.refused); continue; }
      const messages = await page.evaluate(() => window.fluxgateLab.state().messages);
      const note = messages.find((m) => m.includes(file.name)) ?? '';
      const command = /what `([^`]+)` prints/.exec(note)?.[1];
      if (!command) { check(`${tag} ${what}'s notice names its command`, false, note); continue; }
      let cli;
      try {
        cli = execFileSync(resolve(fluxgate), command.split(' ').slice(1), { cwd: dir, encoding: 'utf8', maxBuffer: 64 << 20 });
      } catch (e) {
        cli = e.stdout ?? String(e); // exit 1: some rows undefined, the CSV is still on stdout
      }
      if (what === 'csv:housing') {
        check(`${tag} the housing CSV has the p95 curve the tab plots`,
          file.text.startsWith('beta,inner_diameter,axial_extent,noise_gain,p95_abs_alpha\n') && /,\d[^,\n]*\n/.test(file.text),
          file.text.split('\n').slice(0, 3).join(' | '));
      }
      const ours = file.text.split('\n');
      const theirs = cli.split('\n');
      const at = ours.findIndex((line, i) => line !== theirs[i]);
      check(`${tag} ${file.name} is byte for byte what \`${command.split(' --')[0]} …\` prints`,
        cli === file.text && ours.length > 10,
        `${ours.length - 1} lines; ${command}${at < 0 ? '' : `; line ${at + 1}: lab ${JSON.stringify(ours[at])}, CLI ${JSON.stringify(theirs[at])}`}`);
    }

    // A figure as PNG: the map, with pixels; then the sweep from its tab, and the map again
    // from the Sweep tab: a picture of the map (its shape, not the sweep's), and the Sweep tab
    // still shown after.
    const picture = (href) => page.evaluate(async (href) => {
      const img = new Image();
      img.src = href;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      const data = g.getImageData(0, 0, img.width, img.height).data;
      const colours = new Set();
      for (let i = 0; i < data.length; i += 4) colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
      return { width: img.width, height: img.height, colours: colours.size };
    }, href);
    const png = await download(page, 'png:map');
    let mapShot = null;
    if (png.refused) {
      check(`${tag} the map downloads as PNG`, false, png.refused);
    } else {
      mapShot = await picture(png.href);
      writeFileSync(join(artifacts, `files-${backend}-${png.name}`), Buffer.from(png.href.split(',')[1], 'base64'));
      check(`${tag} the map downloads as ${png.name}, a picture of it`,
        png.href.startsWith('data:image/png') && mapShot.width > 300 && mapShot.height > 150 && mapShot.colours > 100,
        `${mapShot.width}×${mapShot.height} px, ${mapShot.colours} colours`);
    }
    await page.evaluate(() => window.fluxgateLab.set({ analysis: 'sweep' }));
    await frames(page, 5);
    const sweepPng = await download(page, 'png:sweep');
    const mapFromSweep = await download(page, 'png:map');
    if (sweepPng.refused || mapFromSweep.refused || !mapShot) {
      check(`${tag} the map downloads as PNG from the Sweep tab`, false, `${sweepPng.refused} | ${mapFromSweep.refused}`);
    } else {
      const [sweepShot, onTop] = [await picture(sweepPng.href), await picture(mapFromSweep.href)];
      writeFileSync(join(artifacts, `files-${backend}-from-sweep-${mapFromSweep.name}`), Buffer.from(mapFromSweep.href.split(',')[1], 'base64'));
      await frames(page, 5);
      const after = await page.evaluate(() => window.fluxgateLab.state());
      const aspect = (p) => p.width / p.height;
      check(`${tag} png:map from the Sweep tab is a picture of the map, and the Sweep tab stays`,
        mapFromSweep.name === 'fluxgate-map.png' && Math.abs(aspect(onTop) / aspect(mapShot) - 1) < 0.1
          && (onTop.width !== sweepShot.width || onTop.height !== sweepShot.height) && onTop.colours > 100
          && after.map === null,
        `map ${mapShot.width}×${mapShot.height} in its tab, ${onTop.width}×${onTop.height} from the Sweep tab; sweep ${sweepShot.width}×${sweepShot.height}; map tab shown after: ${after.map !== null}`);
    }
    // A figure that cannot be drawn (the budget has not been run) is refused by name.
    const hidden = await page.evaluate(() => window.fluxgateLab.export('png:budget'));
    check(`${tag} the budget's PNG is refused until the budget has run`,
      typeof hidden === 'string' && hidden.includes('run the budget first'), String(hidden));
    const refused = await page.evaluate(() => window.fluxgateLab.export('csv:everything'));
    check(`${tag} an unknown export is refused by name`, typeof refused === 'string' && refused.includes('`csv:everything`'), String(refused));

    // Calibration: a field survey fitted in the page; its stations saved, and `fluxgate
    // calibrate` on them (with the saved believed layout) prints the lab's fitted layout.
    await page.evaluate(() => window.fluxgateLab.set({ analysis: 'calibration', calib_mode: 'field', calib_stations: 40, calib_fit_dip: 1 }));
    const why = await page.evaluate(() => window.fluxgateLab.calibrate());
    await page.waitForFunction(() => window.fluxgateLab.state().calibration?.running === false, null, { timeout: 20000, polling: 20 }).catch(() => {});
    const calibration = (await page.evaluate(() => window.fluxgateLab.state())).calibration;
    check(`${tag} a field survey is fitted in the page`, why === null && calibration?.error === null && calibration?.stations === 40,
      JSON.stringify({ why, calibration }));
    const stationsFile = await download(page, 'csv:stations');
    const believedFile = await download(page, 'layout:believed');
    const fittedFile = await download(page, 'layout:fitted');
    if (stationsFile.refused || believedFile.refused || fittedFile.refused) {
      check(`${tag} the calibration's files download`, false, [stationsFile, believedFile, fittedFile].map((f) => f.refused).join(' | '));
    } else {
      writeFileSync(join(dir, stationsFile.name), stationsFile.text);
      writeFileSync(join(dir, believedFile.name), believedFile.text);
      const messages = await page.evaluate(() => window.fluxgateLab.state().messages);
      const note = messages.find((m) => m.includes(fittedFile.name)) ?? '';
      const command = /what `([^`]+)` prints/.exec(note)?.[1] ?? '';
      const [line, input] = command.split(' < ');
      let cli = '';
      try {
        cli = execFileSync(resolve(fluxgate), line.split(' ').slice(1), { cwd: dir, encoding: 'utf8', input: readFileSync(join(dir, input ?? 'missing')), stdio: ['pipe', 'pipe', 'pipe'] });
      } catch (e) {
        cli = String(e.stderr ?? e);
      }
      check(`${tag} layout-fitted.json is byte for byte what \`fluxgate calibrate …\` prints on the saved stations`,
        cli === fittedFile.text && stationsFile.text.startsWith('gx,gy,gz,Fx,Fy,Fz\n') && stationsFile.text.split('\n').length === 42,
        `${command}; lab ${fittedFile.text.replace(/\s+/g, ' ').slice(0, 120)}…, CLI ${cli.replace(/\s+/g, ' ').slice(0, 120)}…`);
    }

    // Survey: the example survey dropped with its build and profile at its North Sea place;
    // the QC table downloaded is byte for byte what the `fluxgate qc` command its notice
    // names prints, run on the downloaded believed layout and profile files and the survey.
    const examples = new URL('../docs/examples/', import.meta.url);
    const example = (name) => readFileSync(new URL(name, examples), 'utf8');
    // From a fresh state: the checks above left a believed layout set apart from the built
    // one, and the survey's verdicts are the believed layout's (the instrument's).
    await page.evaluate(() => window.fluxgateLab.reset());
    await frames(page, 5);
    await page.evaluate(() => window.fluxgateLab.set({ analysis: 'survey', lat: 58.4, lon: 1.9, alt_km: 0, date: '2026-06-01' }));
    await dropFile(page, 'mwd-built.json', example('mwd-built.json'));
    await frames(page, 5);
    await dropFile(page, 'survey.csv', example('survey.csv'));
    await frames(page, 5);
    await dropFile(page, 'mwd-profile.json', example('mwd-profile.json'));
    await page.waitForFunction(() => window.fluxgateLab.state().survey?.done === true
      && window.fluxgateLab.state().survey?.rows === 30, null, { timeout: 20000, polling: 50 }).catch(() => {});
    const survey = (await page.evaluate(() => window.fluxgateLab.state())).survey;
    check(`${tag} the example survey is read and checked in the page: 27 pass, 3 fail`,
      survey?.rows === 30 && survey?.pass === 27 && survey?.fail === 3 && survey?.undefined === 0,
      JSON.stringify(survey));
    const surveyErrors = await page.evaluate(() => window.fluxgateLab.set({ survey_station: 18 }));
    await frames(page, 3);
    const picked = await page.evaluate(() => window.fluxgateLab.state());
    check(`${tag} set({survey_station: 18}) makes station 19's readings the lab's`,
      surveyErrors.length === 0 && picked.survey?.selected === 18 && picked.measured?.source === 'survey' && picked.measured?.station === 18,
      JSON.stringify({ surveyErrors, survey: picked.survey, measured: picked.measured }));
    const qcFile = await download(page, 'csv:survey-qc');
    // The QC table's notice, read before the next downloads' notices take its place.
    const qcMessages = await page.evaluate(() => window.fluxgateLab.state().messages);
    const profileFile = await download(page, 'survey-profile');
    const surveyBelieved = await download(page, 'layout:believed');
    if (qcFile.refused || profileFile.refused || surveyBelieved.refused) {
      check(`${tag} the survey's files download`, false, [qcFile, profileFile, surveyBelieved].map((f) => f.refused).join(' | '));
    } else {
      writeFileSync(join(dir, profileFile.name), profileFile.text);
      writeFileSync(join(dir, surveyBelieved.name), surveyBelieved.text);
      writeFileSync(join(dir, 'survey.csv'), example('survey.csv'));
      const note = qcMessages.find((m) => m.includes(qcFile.name)) ?? '';
      const command = /what `([^`]+)` prints/.exec(note)?.[1] ?? '';
      const [line, input] = command.split(' < ');
      let cli = '';
      try {
        cli = execFileSync(resolve(fluxgate), line.split(' ').slice(1), { cwd: dir, encoding: 'utf8', input: readFileSync(join(dir, input ?? 'missing')), stdio: ['pipe', 'pipe', 'pipe'] });
      } catch (e) {
        cli = String(e.stdout ?? '') || String(e.stderr ?? e);
      }
      check(`${tag} survey-qc.csv is byte for byte what \`fluxgate qc …\` prints on the saved files`,
        cli === qcFile.text && qcFile.text.startsWith('station,depth_m,alpha,') && qcFile.text.split('\n').length === 32,
        `${command}; lab ${qcFile.text.slice(0, 120)}…, CLI ${cli.slice(0, 120)}…`);
    }

    // Export → Review report: two candidates pinned by script, their budgets run a slice per
    // frame in the Compare tab; the HTML and the JSON are byte for byte what the `fluxgate
    // report` commands the notice names print on the candidates' files downloaded with them.
    await page.evaluate(() => window.fluxgateLab.set({ analysis: 'compare', budget_samples: 300, req_p95_abs_alpha: 0.5, req_bore_mm: 30 }));
    await page.evaluate(() => window.fluxgateLab.set({ pin: 'A' }));
    // The drawing is the believed layout when one is set apart (a believed file was dropped
    // above): set both, so B's drawing is 45°, −45° either way.
    await page.evaluate(() => window.fluxgateLab.set({ beta1: 45, beta2: -45, cal_beta1: 45, cal_beta2: -45 }));
    await page.evaluate(() => window.fluxgateLab.set({ pin: 'B' }));
    const ready = await page.waitForFunction(() => {
      const c = window.fluxgateLab.state().candidates;
      return c.length === 2 && c.every((x) => x.verdicts !== null);
    }, null, { timeout: 120000, polling: 100 }).then(() => true, () => false);
    const candidates = await page.evaluate(() => window.fluxgateLab.state().candidates);
    check(`${tag} state().candidates lists {name, layout, verdicts} once the budgets have run`,
      ready && candidates.map((c) => c.name).join() === 'A,B' && candidates[1].layout.beta1 === 45
        && candidates.every((c) => c.verdicts.p95_abs_alpha?.limit === 0.5 && typeof c.verdicts.bore_mm?.pass === 'boolean'),
      JSON.stringify(candidates));
    const reviewDir = mkdtempSync(join(tmpdir(), 'fluxgate-review-'));
    const first = await page.evaluate(() => window.__downloads.length);
    const reviewRefused = await page.evaluate(() => window.fluxgateLab.export('review'));
    // The HTML, the JSON, two files per candidate and the requirements.
    const got = reviewRefused === null && await page.waitForFunction((n) => window.__downloads.length >= n + 7, first, { timeout: 10000, polling: 20 }).then(() => true, () => false);
    if (!got) {
      check(`${tag} Export → Review report downloads its seven files`, false, String(reviewRefused));
    } else {
      const files = await page.evaluate(async (n) => Promise.all(window.__downloads.slice(n).map(async (d) => ({ name: d.name, text: await window.__blobs[d.href].text() }))), first);
      for (const f of files) if (!f.name.startsWith('review-report.')) writeFileSync(join(reviewDir, f.name), f.text);
      const messages = await page.evaluate(() => window.fluxgateLab.state().messages);
      const note = messages.find((m) => m.includes('review-report.html')) ?? '';
      const commands = [...note.matchAll(/`(fluxgate report [^`]+)`/g)].map((m) => m[1]);
      check(`${tag} the review's notice names the two fluxgate report commands`, commands.length === 2, note);
      for (const command of commands) {
        const output = /--output (\S+)/.exec(command)?.[1];
        const ours = files.find((f) => f.name === output);
        let cli = '';
        try {
          execFileSync(resolve(fluxgate), command.split(' ').slice(1), { cwd: reviewDir, encoding: 'utf8', maxBuffer: 64 << 20 });
          cli = readFileSync(join(reviewDir, output), 'utf8');
        } catch (e) {
          cli = String(e.stderr ?? e);
        }
        const a = (ours?.text ?? '').split('\n');
        const b = cli.split('\n');
        const at = a.findIndex((line, i) => line !== b[i]);
        check(`${tag} ${output} is byte for byte what \`fluxgate report …\` prints on the exported files`,
          ours !== undefined && cli === ours.text && a.length > 20,
          `${command}${at < 0 ? '' : `; line ${at + 1}: lab ${JSON.stringify(a[at])}, CLI ${JSON.stringify(b[at])}`}`);
      }
    }

    // Reset everything: the defaults, and nothing saved for the next visit.
    await page.evaluate(() => window.fluxgateLab.reset());
    await frames(page, 20);
    state = await page.evaluate(() => window.fluxgateLab.state());
    await page.goto(`${base}/`, { waitUntil: 'load' });
    await page.reload({ waitUntil: 'load' });
    await waitForApp(page);
    const after = await page.evaluate(() => window.fluxgateLab.state());
    check(`${tag} reset everything brings back a first visit's state, now and on the next visit`,
      state.params.alpha === 30 && state.params.beta1 === 35 && after.params.alpha === 30 && after.params.beta1 === 35,
      `α ${state.params.alpha} then ${after.params.alpha}`);
    await page.screenshot({ path: join(artifacts, `files-${backend}.png`) });
    check(`${tag} no console errors`, errors.length === 0, errors.slice(0, 3).join(' | '));
    await context.close();

    // A first visit from a Russian browser opens in Russian; an English one in English.
    for (const [locale, expected] of [['ru-RU', 'ru'], ['en-GB', 'en']]) {
      const fresh = await browser.newContext({ viewport: { width: 1440, height: 900 }, locale });
      const p = await fresh.newPage();
      await p.goto(`${base}/`, { waitUntil: 'load' });
      await waitForApp(p);
      const s = await p.evaluate(() => window.fluxgateLab.state());
      check(`${tag} a first visit from a ${locale} browser opens in ${expected}`,
        s.lang === expected && !(await p.evaluate(() => location.hash)).includes('lang='),
        `lang ${s.lang}`);
      await fresh.close();
    }
  } catch (e) {
    check(`${tag} suite ran to the end`, false, String(e?.stack ?? e));
  } finally {
    await browser.close();
  }
}
