// What web/marks.mjs and web/floor.mjs share: their arguments, the e2e's Chromium flags for
// each backend (web/e2e.mjs has the same), and a median.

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
