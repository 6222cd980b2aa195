// Bundle src/main.js (three.js + urdf-loader) into the Python package's static folder. Deterministic:
// the same sources and package-lock.json give the same bytes (a test rebuilds and compares).
import * as esbuild from 'esbuild';

const outfile = process.argv[2] || '../service/gmmgrasp/viewer/static/viewer.js';
await esbuild.build({
  entryPoints: ['src/main.js'],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  legalComments: 'eof',
  charset: 'utf8',
  outfile,
  logLevel: 'warning',
});
