// A live sensor without hardware: a fake `navigator.serial`, injected before the page loads,
// whose requestPort() returns a port streaming `fluxgate emit`'s lines (the built CLI's) in
// random chunks, as a USB board's driver hands them over.
//
// Always checked (the Web Serial port, through fluxgateLab.serialProbe()): the picker is
// asked and the port opened at the baud rate with a large browser buffer; every byte arrives,
// in order, whatever the chunks; an unplug mid-stream closes the port with its reason after
// the bytes before it; a flood not polled is dropped and counted (the buffer stays bounded);
// close() cancels the reader and closes the port; a cancelled picker, a browser without Web
// Serial and a page outside a secure context each say so in a sentence.
//
// Then the lab itself, driven as a script would (`set({live: 'serial', live_baud: 115200})`):
// the live angles equal `fluxgate solve --format` on the same lines; an unplug gives a notice
// and keeps the state; a flood of 2000 lines/s keeps frames coming (the longest is reported);
// `set({live_record: 1})` records and `export('csv:recording')` saves the CSV and its profile,
// which the notice's `fluxgate solve --profile` reads back to the bytes `fluxgate solve
// --format motioncal` gives on the same lines; a replay of it gives the same angles.

import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { resolve } from 'node:path';

const LAYOUT = { beta1: 35, beta2: 35, dbeta1: 0.4, dbeta2: 0, delta_x: 0, delta_y: -0.2, lambda: 0, epsilon: 0 };
const UNPLUGGED = 'The board was unplugged, or the device hung up.';

// Runs in the page before anything else: the fake port and its controls (window.__fakeSerial).
function installFakeSerial(mode) {
  if (mode === 'absent') {
    Object.defineProperty(Navigator.prototype, 'serial', { configurable: true, get: () => undefined });
    return;
  }
  if (mode === 'insecure') {
    Object.defineProperty(window, 'isSecureContext', { configurable: true, get: () => false });
    return;
  }
  const fake = {
    requested: 0, openedWith: null, opens: 0, closes: 0, cancels: 0, refuse: false, unplugged: false,
    controller: null, sent: 0, sentBytes: [],
  };
  class FakeSerialPort extends EventTarget {
    constructor() { super(); this.isOpen = false; this.stream = null; }
    getInfo() { return { usbVendorId: 0x2341, usbProductId: 0x0043 }; }
    async open(options) {
      if (this.isOpen) throw new DOMException('The port is already open.', 'InvalidStateError');
      this.isOpen = true;
      fake.opens += 1;
      fake.openedWith = { ...options };
    }
    get readable() {
      if (!this.isOpen || fake.unplugged) return null;
      if (!this.stream) {
        this.stream = new ReadableStream({
          start: (c) => { fake.controller = c; },
          cancel: () => { fake.cancels += 1; fake.controller = null; this.stream = null; },
        });
      }
      return this.stream;
    }
    async close() { this.isOpen = false; this.stream = null; fake.controller = null; fake.closes += 1; }
  }
  const port = new FakeSerialPort();
  // Chunks go into the port's stream; kept for the checks (`keep` false: counted only).
  fake.push = (bytes, keep = true) => {
    if (!fake.controller) return false;
    fake.controller.enqueue(bytes);
    fake.sent += bytes.length;
    if (keep) fake.sentBytes.push(bytes);
    return true;
  };
  fake.sentConcat = () => {
    const out = new Uint8Array(fake.sentBytes.reduce((n, b) => n + b.length, 0));
    let at = 0;
    for (const b of fake.sentBytes) { out.set(b, at); at += b.length; }
    return out;
  };
  fake.reset = () => { fake.sent = 0; fake.sentBytes = []; fake.unplugged = false; };
  fake.unplug = () => {
    fake.unplugged = true;
    const c = fake.controller;
    fake.controller = null;
    port.stream = null;
    if (c) c.error(new DOMException('The device has been lost.', 'NetworkError'));
    port.dispatchEvent(new Event('disconnect'));
  };
  // Streams `text` in random chunks (1..maxChunk bytes, seeded) every `everyMs`; `stopAfter`
  // bytes, if given, then unplugs. Resolves with the bytes pushed.
  fake.stream = (text, { maxChunk = 300, everyMs = 4, perTick = 4, seed = 1, unplugAfter = null } = {}) => new Promise((done) => {
    const bytes = new TextEncoder().encode(text);
    let s = seed >>> 0;
    const random = () => { s = (s + 0x6d2b79f5) >>> 0; let t = s; t = Math.imul(t ^ (t >>> 15), t | 1); t ^= t + Math.imul(t ^ (t >>> 7), t | 61); return ((t ^ (t >>> 14)) >>> 0) / 4294967296; };
    let at = 0;
    const timer = setInterval(() => {
      for (let k = 0; k < perTick && at < bytes.length; k += 1) {
        if (unplugAfter !== null && at >= unplugAfter) break;
        const n = Math.min(bytes.length - at, 1 + Math.floor(random() * maxChunk));
        if (!fake.push(bytes.slice(at, at + n))) break;
        at += n;
      }
      if (at >= bytes.length || (unplugAfter !== null && at >= unplugAfter) || !fake.controller) {
        clearInterval(timer);
        if (unplugAfter === null || at < unplugAfter) { done(at); return; }
        // Pulled out once what was sent has been read (erroring a stream drops its queue).
        const drained = setInterval(() => {
          if (fake.controller && fake.controller.desiredSize < 1) return;
          clearInterval(drained);
          fake.unplug();
          done(at);
        }, 1);
      }
    }, everyMs);
  });
  const serial = {
    async requestPort() {
      fake.requested += 1;
      if (fake.refuse) throw new DOMException('No port selected by the user.', 'NotFoundError');
      return port;
    },
    async getPorts() { return [port]; },
    addEventListener() {},
    removeEventListener() {},
  };
  Object.defineProperty(Navigator.prototype, 'serial', { configurable: true, get: () => serial });
  window.__fakeSerial = fake;
}

// In the page: polls the probe once a frame until `until` ('opened', 'closed', or a number of
// bytes, held or dropped) or `ms` pass; compares what arrived with what the fake sent there.
async function drainProbe(page, { ms = 10000, until = 'closed', maxBytes = 65536 } = {}) {
  return page.evaluate(async ({ ms, until, maxBytes }) => {
    const got = [];
    let total = 0;
    let opened = null;
    let end = null;
    let dropped = 0;
    const start = performance.now();
    while (performance.now() - start < ms) {
      const r = window.fluxgateLab.serialProbe(`poll:${maxBytes}`);
      if (r) {
        if (r.opened !== null) opened = r.opened;
        if (r.bytes.length) { got.push(r.bytes); total += r.bytes.length; }
        dropped = r.dropped;
        if (r.closed) { end = { reason: r.reason }; break; }
      }
      if (until === 'opened' && opened !== null) break;
      if (typeof until === 'number' && total + dropped >= until) break;
      await new Promise((f) => requestAnimationFrame(f));
    }
    const all = new Uint8Array(total);
    let at = 0;
    for (const b of got) { all.set(b, at); at += b.length; }
    const sent = window.__fakeSerial ? window.__fakeSerial.sentConcat() : new Uint8Array();
    let firstDifference = -1;
    for (let i = 0; i < Math.min(all.length, sent.length); i += 1) if (all[i] !== sent[i]) { firstDifference = i; break; }
    return { total, opened, end, dropped, sent: window.__fakeSerial?.sent ?? 0, samePrefix: firstDifference < 0, firstDifference, sentKept: sent.length };
  }, { ms, until, maxBytes });
}

// Downloads are links the app clicks: recorded, each Blob kept behind its URL (as files-suite).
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

export async function runLive({ chromium, executablePath, flags, backend, base, artifacts, join, fluxgate, helpers }) {
  const { check, waitForApp, frames } = helpers;
  const tag = `[live ${backend}]`;
  console.log(`\n== a live sensor through a fake navigator.serial (${backend})`);
  const dir = mkdtempSync(join(tmpdir(), 'fluxgate-live-'));
  const layoutFile = join(dir, 'layout.json');
  writeFileSync(layoutFile, JSON.stringify(LAYOUT));
  const cli = (args, input = '') => execFileSync(resolve(fluxgate), args, { cwd: dir, input, encoding: 'utf8', maxBuffer: 256 << 20 });
  const emit = (count, motion, seed = 1) => cli(['emit', '--layout', layoutFile, '--format', 'motioncal', '--rate', '0', '--count', String(count), '--motion', motion, '--seed', String(seed)]);
  const browser = await chromium.launch({ executablePath, headless: true, args: flags });
  try {
    const context = await browser.newContext({ viewport: { width: 1440, height: 900 }, colorScheme: 'dark' });
    await context.addInitScript(installFakeSerial, 'present');
    await context.addInitScript(recordDownloads);
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
    await page.goto(`${base}/`, { waitUntil: 'load' });
    await waitForApp(page);

    // 1. The picker, the port opened, every byte in order through random chunks.
    const lines = emit(3000, 'tumble', 7);
    const refused = await page.evaluate(() => window.fluxgateLab.serialProbe('open:115200'));
    let drained = await drainProbe(page, { ms: 5000, until: 'opened' });
    const fake = () => page.evaluate(() => { const f = window.__fakeSerial; return { requested: f.requested, opens: f.opens, closes: f.closes, cancels: f.cancels, openedWith: f.openedWith }; });
    let f = await fake();
    check(`${tag} the port picker is asked and the port opened at the baud rate, with a large buffer`,
      refused === null && f.requested === 1 && f.opens === 1 && f.openedWith?.baudRate === 115200
        && f.openedWith?.bufferSize >= 65536 && drained.opened === 'Arduino (USB 2341:0043)',
      `refused ${refused}; ${JSON.stringify(f)}; opened as ${drained.opened}`);
    const pushed = page.evaluate((text) => window.__fakeSerial.stream(text, { seed: 3 }), lines);
    drained = await drainProbe(page, { ms: 20000, until: Buffer.byteLength(lines) });
    await pushed;
    check(`${tag} every byte of fluxgate emit's ${lines.split('\n').length - 1} lines arrives, in order, through random chunks`,
      drained.total === Buffer.byteLength(lines) && drained.samePrefix && drained.dropped === 0 && drained.end === null,
      `${drained.total} of ${Buffer.byteLength(lines)} bytes; first difference at ${drained.firstDifference}; dropped ${drained.dropped}`);

    // 2. Unplugged mid-stream: the bytes before it, then the reason.
    await page.evaluate(() => window.__fakeSerial.reset());
    const half = Math.floor(Buffer.byteLength(lines) / 2);
    const unplugging = page.evaluate(({ text, half }) => window.__fakeSerial.stream(text, { seed: 4, unplugAfter: half }), { text: lines, half });
    drained = await drainProbe(page, { ms: 20000 });
    const sentBeforeUnplug = await unplugging;
    check(`${tag} an unplug mid-stream closes the port with its reason, after every byte before it`,
      drained.end?.reason === UNPLUGGED && drained.total === sentBeforeUnplug && drained.samePrefix && sentBeforeUnplug >= half,
      `${drained.total} of ${sentBeforeUnplug} bytes before the unplug; ${JSON.stringify(drained.end)}`);
    f = await fake();
    check(`${tag} … and the port is closed`, f.closes === 1, JSON.stringify(f));

    // 3. A flood not polled: dropped and counted, the buffer bounded.
    await page.evaluate(() => window.__fakeSerial.reset());
    await page.evaluate(() => window.fluxgateLab.serialProbe('open:2000000'));
    await drainProbe(page, { ms: 5000, until: 'opened' });
    const flooded = await page.evaluate(async () => {
      const chunk = new TextEncoder().encode('Raw:1,2,8192,0,0,0,200,30,-400\r\n'.repeat(2000)); // 66 kB
      for (let i = 0; i < 48; i += 1) window.__fakeSerial.push(chunk, false);
      await new Promise((f) => setTimeout(f, 300)); // the reader takes it all in, unpolled
      return window.__fakeSerial.sent;
    });
    drained = await drainProbe(page, { ms: 5000, until: flooded });
    check(`${tag} a flood that is not polled is dropped and counted; the buffer stays bounded`,
      drained.dropped > 0 && drained.total + drained.dropped === flooded && drained.total <= (1 << 20),
      `${flooded} bytes sent: ${drained.total} held and read, ${drained.dropped} dropped`);

    // 4. close(): the reader cancelled, the port closed, no reason.
    await page.evaluate(() => window.fluxgateLab.serialProbe('close'));
    drained = await drainProbe(page, { ms: 3000 });
    await page.waitForTimeout(100);
    f = await fake();
    check(`${tag} close() cancels the reader and closes the port`,
      drained.end !== null && drained.end.reason === null && f.cancels >= 1 && f.closes === 2, `${JSON.stringify(drained.end)}; ${JSON.stringify(f)}`);

    // 5. The picker cancelled.
    await page.evaluate(() => { window.__fakeSerial.refuse = true; });
    await page.evaluate(() => window.fluxgateLab.serialProbe('open:115200'));
    drained = await drainProbe(page, { ms: 3000 });
    check(`${tag} a cancelled port picker closes with a sentence`, drained.end?.reason === 'No port was chosen.', JSON.stringify(drained.end));
    await page.evaluate(() => { window.__fakeSerial.refuse = false; window.__fakeSerial.reset(); });

    await runPipeline({ page, tag, cli, emit, layoutFile, dir, frames, check, artifacts, join, backend });
    check(`${tag} no console errors`, errors.length === 0, errors.slice(0, 3).join(' | '));
    await context.close();

    // 6. No Web Serial; not a secure context: a sentence each, offering the other sources.
    for (const [mode, says] of [['absent', 'This browser has no Web Serial'], ['insecure', 'Web Serial needs a secure context']]) {
      const other = await browser.newContext({ viewport: { width: 1440, height: 900 } });
      await other.addInitScript(installFakeSerial, mode);
      const p = await other.newPage();
      await p.goto(`${base}/`, { waitUntil: 'load' });
      await waitForApp(p);
      const why = await p.evaluate(() => window.fluxgateLab.serialProbe('open:115200'));
      check(`${tag} ${mode === 'absent' ? 'a browser without Web Serial' : 'a page outside a secure context'} says so and offers the other sources`,
        typeof why === 'string' && why.startsWith(says) && why.includes('simulated board or a recording'), String(why));
      await other.close();
    }
  } catch (e) {
    check(`${tag} suite ran to the end`, false, String(e?.stack ?? e));
  } finally {
    await browser.close();
  }
}

// The lab's live pipeline (issue 20), driven as a script would. Written against the interface
// the issue fixes: set({live, live_baud}), state().live, state().solutions, state().measured.
async function runPipeline({ page, tag, cli, emit, layoutFile, dir, frames, check, artifacts, join, backend }) {
  const angles = (csv) => csv.trim().split('\n').slice(1).map((row) => row.split(',').slice(0, 3).map(Number));
  const close = (a, b) => a.every((x, i) => Math.abs(x - b[i]) < 1e-9);
  await page.evaluate((layout) => window.fluxgateLab.set(layout), LAYOUT);
  const lines = emit(600, 'still:30,60,45');
  const expected = angles(cli(['solve', '--format', 'motioncal', '--layout', layoutFile, '--method', 'exact'], lines)).at(-1);
  const problems = await page.evaluate(() => window.fluxgateLab.set({ live: 'serial', live_baud: 115200 }));
  await page.waitForFunction(() => window.fluxgateLab.state().live?.connected === true, null, { timeout: 10000, polling: 50 });
  await page.evaluate((text) => window.__fakeSerial.stream(text, { seed: 5 }), lines);
  await page.waitForFunction(() => (window.fluxgateLab.state().live?.parsed ?? 0) >= 600, null, { timeout: 20000, polling: 50 });
  await frames(page, 3);
  let state = await page.evaluate(() => window.fluxgateLab.state());
  const exact = state.solutions.exact;
  const lab = [exact.alpha, exact.theta, exact.phi];
  check(`${tag} the live angles equal fluxgate solve --format motioncal on the same lines`,
    problems.length === 0 && state.live.source === 'serial' && state.live.baud === 115200 && state.live.format === 'motioncal'
      && state.measured?.source === 'live' && close(lab, expected),
    `lab ${lab.join(', ')}; CLI ${expected.join(', ')}; live ${JSON.stringify(state.live)}; problems ${problems}`);

  // Unplugged mid-stream: a notice, the state kept.
  const before = JSON.stringify([state.params, state.believed]);
  await page.evaluate(() => window.__fakeSerial.reset());
  await page.evaluate((text) => window.__fakeSerial.stream(text, { seed: 6, unplugAfter: 5000 }), lines);
  await page.waitForFunction(() => window.fluxgateLab.state().live?.connected === false, null, { timeout: 10000, polling: 50 });
  state = await page.evaluate(() => window.fluxgateLab.state());
  check(`${tag} an unplug mid-stream gives a notice and keeps the state`,
    state.messages.some((m) => m.includes(UNPLUGGED)) && JSON.stringify([state.params, state.believed]) === before && state.live.lines >= 600,
    `${state.messages.join(' | ')}; live ${JSON.stringify(state.live)}`);

  // A flood: 2000 lines/s for 5 s; frames keep coming — as often as with the stream idle (the
  // frame rate of headless Chromium's software GPU on this machine is the baseline), the
  // longest reported.
  await page.evaluate(() => { window.__fakeSerial.reset(); });
  await page.evaluate(() => window.fluxgateLab.set({ live: 'serial', live_baud: 115200 }));
  await page.waitForFunction(() => window.fluxgateLab.state().live?.connected === true, null, { timeout: 10000, polling: 50 });
  const countFrames = (ms) => page.evaluate((ms) => new Promise((done) => {
    const start = performance.now();
    let n = 0;
    const tick = (t) => { n += 1; if (t - start < ms) requestAnimationFrame(tick); else done(n / ((t - start) / 1000)); };
    requestAnimationFrame(tick);
  }), ms);
  const idleFps = await countFrames(3000);
  await page.evaluate(() => window.fluxgateLab.clearFrameTimes());
  const flood = emit(10000, 'tumble', 8);
  const t0 = Date.now();
  const [, floodFps] = await Promise.all([
    page.evaluate((text) => window.__fakeSerial.stream(text, { seed: 9, maxChunk: 200, everyMs: 10, perTick: 7 }), flood), // ≈ 2000 lines/s
    countFrames(4000),
  ]);
  const seconds = (Date.now() - t0) / 1000;
  // Every line accounted for once the lab has read what the port holds: parsed, or dropped
  // and counted.
  await page.waitForFunction(() => { const l = window.fluxgateLab.state().live; return l && l.parsed + l.dropped + l.malformed >= 10000; }, null, { timeout: 30000, polling: 100 }).catch(() => {});
  const times = await page.evaluate(() => window.fluxgateLab.frameTimes());
  const longest = Math.max(...times.map((t) => t.total));
  state = await page.evaluate(() => window.fluxgateLab.state());
  console.log(`  ${tag} flood: ${(10000 / seconds).toFixed(0)} lines/s for ${seconds.toFixed(1)} s; ${floodFps.toFixed(1)} frames/s (${idleFps.toFixed(1)} with the stream idle), ${times.length} frames, the longest ${longest.toFixed(1)} ms of the app's CPU; live ${JSON.stringify(state.live)}`);
  check(`${tag} a flood of 2000 lines/s keeps frames coming (the longest frame reported)`,
    times.length >= 3 && floodFps >= 0.5 * idleFps && longest < 250 && state.live.parsed + state.live.dropped === 10000 && state.live.malformed === 0
      && !(await page.evaluate(() => window.fluxgateLab.hasPanicked())),
    `${floodFps.toFixed(1)} frames/s in the flood, ${idleFps.toFixed(1)} idle; ${times.length} frames in ${seconds.toFixed(1)} s, the longest ${longest.toFixed(1)} ms; parsed ${state.live.parsed}, dropped ${state.live.dropped}, malformed ${state.live.malformed}`);

  // Record, download, and the CLI reads it back: the notice's `fluxgate solve --profile`
  // command on the saved CSV gives, after the columns it passes through, exactly the bytes of
  // `fluxgate solve --format motioncal` on the lines the board sent, a row for each.
  const nothing = await page.evaluate(() => window.fluxgateLab.export('csv:recording'));
  check(`${tag} export('csv:recording') with nothing recorded refuses by name`,
    typeof nothing === 'string' && nothing.startsWith('nothing is being recorded'), String(nothing));
  const settled = await page.evaluate(async () => {
    // The flood's last bytes read: the counters still for a few frames.
    let last = -1;
    for (let still = 0; still < 5;) {
      await new Promise((f) => requestAnimationFrame(f));
      const n = window.fluxgateLab.state().live?.lines ?? 0;
      still = n === last ? still + 1 : 0;
      last = n;
    }
    return window.fluxgateLab.state().live.parsed;
  });
  const recordProblems = await page.evaluate(() => window.fluxgateLab.set({ live_record: 1 }));
  await page.evaluate((text) => window.__fakeSerial.stream(text, { seed: 10 }), lines);
  await page.waitForFunction((n) => (window.fluxgateLab.state().live?.parsed ?? 0) >= n + 600, settled, { timeout: 20000, polling: 50 });
  const recordingOn = (await page.evaluate(() => window.fluxgateLab.state().live)).recording;
  const downloadsBefore = await page.evaluate(() => window.__downloads.length);
  const refused = await page.evaluate(() => window.fluxgateLab.export('csv:recording'));
  await page.waitForFunction((n) => window.__downloads?.length >= n + 2, downloadsBefore, { timeout: 10000, polling: 20 }).catch(() => {});
  const saved = await page.evaluate(async (n) => Promise.all(window.__downloads.slice(n).map(async (d) => ({ name: d.name, text: await window.__blobs[d.href].text() }))), downloadsBefore);
  const recording = saved.find((d) => d.name === 'live-recording.csv');
  const profile = saved.find((d) => d.name === 'live-recording.profile.json');
  const after = await page.evaluate(() => window.fluxgateLab.state());
  check(`${tag} set({live_record: 1}) records; export('csv:recording') saves the CSV and its profile and stops`,
    recordProblems.length === 0 && recordingOn === true && refused === null && recording && profile && after.live.recording === false,
    `problems ${recordProblems}; recording ${recordingOn} → ${after.live.recording}; export ${refused}; saved ${saved.map((d) => d.name)}`);
  if (!recording || !profile) return;
  for (const d of saved) writeFileSync(join(dir, d.name), d.text);
  writeFileSync(join(dir, 'layout-believed.json'), JSON.stringify(LAYOUT));
  const notice = after.messages.find((m) => m.includes(recording.name)) ?? '';
  const command = /what `([^`]+)` reads/.exec(notice)?.[1] ?? '';
  const [args, input] = command.split(' < ');
  const words = (args ?? '').split(' ').slice(1);
  let printed = '';
  let direct = '';
  try {
    printed = cli(words, recording.text);
    const at = words.indexOf('--profile');
    const lineArgs = [...words.slice(0, at), ...words.slice(at + 2), '--format', 'motioncal'];
    direct = cli(lineArgs, lines);
  } catch (e) { printed = String(e.stderr ?? e); }
  const outRows = printed.trimEnd().split('\n');
  const skip = outRows[0].split(',').indexOf('alpha');
  const anglesOnly = outRows.map((row) => row.split(',').slice(skip).join(',')).join('\n') + '\n';
  const rows = recording.text.trimEnd().split('\n').length - 1;
  check(`${tag} the recording read by the notice's fluxgate solve --profile gives, row for row, the bytes of fluxgate solve --format motioncal on the board's lines`,
    command.startsWith('fluxgate solve --profile live-recording.profile.json ') && input === 'live-recording.csv'
      && skip > 0 && direct.length > 0 && anglesOnly === direct && rows === 600 && outRows.length === 601,
    `${command}; ${rows} rows recorded, ${outRows.length - 1} solved; first rows ${outRows.slice(0, 2).join(' | ')} vs ${direct.split('\n').slice(0, 2).join(' | ')}`);
  await page.screenshot({ path: join(artifacts, `live-${backend}.png`) });

  // Replay: the recording dropped onto the canvas plays, and gives the same angles.
  await page.evaluate(({ name, text }) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([text], name, { type: 'text/csv' }));
    const canvas = document.getElementById('fluxgate_canvas');
    for (const type of ['dragenter', 'dragover', 'drop']) canvas.dispatchEvent(new DragEvent(type, { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, recording);
  await page.waitForFunction(() => window.fluxgateLab.state().live?.source === 'replay', null, { timeout: 10000, polling: 50 });
  await page.waitForFunction(() => (window.fluxgateLab.state().live?.parsed ?? 0) >= 600, null, { timeout: 30000, polling: 50 });
  state = await page.evaluate(() => window.fluxgateLab.state());
  const replayed = [state.solutions.exact.alpha, state.solutions.exact.theta, state.solutions.exact.phi];
  check(`${tag} a replay gives the same angles`, close(replayed, expected), `replay ${replayed.join(', ')}; CLI ${expected.join(', ')}`);
  // set({live: 'off'}) stops a replay, as the Off button does.
  await page.evaluate(() => window.fluxgateLab.set({ live: 'off' }));
  const stopped = await page.waitForFunction(() => window.fluxgateLab.state().live === null && window.fluxgateLab.state().measured === null, null, { timeout: 10000, polling: 50 })
    .then(() => true, () => false);
  check(`${tag} set({live: 'off'}) stops a replay`, stopped, JSON.stringify(await page.evaluate(() => window.fluxgateLab.state().live)));
}
