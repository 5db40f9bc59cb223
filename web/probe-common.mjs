// What web/marks.mjs, web/floor.mjs and web/drag-probe.mjs share: their arguments, the e2e's
// Chromium flags for each backend (web/e2e.mjs has the same), a median, and the profiler's
// tables.

// `--name value` pairs (a bare `--name` is `'true'`).
export function parseArgs(argv) {
  return Object.fromEntries(
    argv.reduce((pairs, a, i, all) => {
      if (a.startsWith('--')) pairs.push([a.slice(2), all[i + 1] && !all[i + 1].startsWith('--') ? all[i + 1] : 'true']);
      return pairs;
    }, []),
  );
}

const BACKEND_FLAGS = {
  webgl2: ['--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  webgpu: ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-angle=vulkan', '--use-vulkan=swiftshader'],
};

// Chromium's flags for `backend` ('webgl2' or 'webgpu'), as the e2e launches it.
export function chromiumFlags(backend) {
  const flags = BACKEND_FLAGS[backend];
  if (!flags) throw new Error(`unknown backend ${backend}: webgl2 or webgpu`);
  return [
    '--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--disable-quic', ...flags,
  ];
}

// The median of `xs` (the lower of the two middle values when there is an even number).
export function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor((s.length - 1) / 2)];
}

// Prints the `top` functions of a CPU profile (the DevTools protocol's `Profiler.stop`) by
// each of `tables` ('self': the samples in the function itself; 'inclusive': in it or what it
// called, each sample counted once per function on its stack), headed by `title`. With
// `within`, only the samples with a function whose name contains it on their stack.
export function printProfile(profile, { top, title, tables = ['inclusive'], within, digits = 1 }) {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const name = (id) => byId.get(id).callFrame.functionName || '(anonymous)';
  const inside = (id) => {
    for (; id !== undefined; id = parent.get(id)) if (name(id).includes(within)) return true;
    return false;
  };
  const found = { self: new Map(), inclusive: new Map() };
  for (let i = 0; i < profile.samples.length; i += 1) {
    const ms = (profile.timeDeltas[i + 1] ?? 0) / 1000;
    const leaf = profile.samples[i];
    if (within && !inside(leaf)) continue;
    found.self.set(name(leaf), (found.self.get(name(leaf)) ?? 0) + ms);
    const seen = new Set();
    for (let id = leaf; id !== undefined; id = parent.get(id)) {
      if (!seen.has(name(id))) found.inclusive.set(name(id), (found.inclusive.get(name(id)) ?? 0) + ms);
      seen.add(name(id));
    }
  }
  for (const table of tables) {
    console.log(`-- ${title}: ${top} functions by ${table} time`);
    for (const [n, ms] of [...found[table]].sort((a, b) => b[1] - a[1]).slice(0, top)) {
      console.log(`${ms.toFixed(digits).padStart(8)} ms  ${n.slice(0, 140)}`);
    }
  }
}
