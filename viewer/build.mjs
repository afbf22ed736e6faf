// Bundles the viewer into the scripts carrot view inlines into each page: dist/viewer.js (every
// page) and dist/viewer-3d.js (three.js and the biped view, only in pages with MuJoCo episodes).
import * as esbuild from 'esbuild';

const common = {
  bundle: true,
  minify: process.env.CARROT_VIEWER_DEBUG !== '1',
  format: 'iife',
  target: ['es2020'],
  loader: { '.css': 'text' },
  legalComments: 'none',
  logLevel: 'warning',
};
await esbuild.build({ ...common, entryPoints: ['src/main.js'], outfile: 'dist/viewer.js' });
await esbuild.build({ ...common, entryPoints: ['src/body3d.js'], outfile: 'dist/viewer-3d.js' });
