// viridis (matplotlib's default colormap), 9 stops, linearly interpolated: the report's figures and
// the viewer colour probabilities alike. Hand-written: three.js has no colormaps, and a 9-stop table
// is smaller than any colormap package.
const STOPS = [
  [0.267, 0.005, 0.329], [0.279, 0.175, 0.483], [0.230, 0.322, 0.546], [0.173, 0.449, 0.558],
  [0.128, 0.567, 0.551], [0.153, 0.680, 0.504], [0.363, 0.786, 0.388], [0.678, 0.864, 0.190],
  [0.993, 0.906, 0.144],
];

export function viridis(t) {
  const x = Math.min(Math.max(Number.isFinite(t) ? t : 0, 0), 1) * (STOPS.length - 1);
  const i = Math.min(Math.floor(x), STOPS.length - 2);
  const u = x - i;
  const a = STOPS[i];
  const b = STOPS[i + 1];
  return [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])];
}
