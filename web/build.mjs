// Bundles the viewer into one script that `telecosim view` inlines into
// each page: node build.mjs OUTPUT.js
import { build } from 'esbuild';

const output = process.argv[2];
if (!output) {
  console.error('usage: node build.mjs OUTPUT.js');
  process.exit(2);
}
await build({
  entryPoints: [new URL('./src/main.js', import.meta.url).pathname],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  loader: { '.css': 'text' },
  legalComments: 'eof',
  outfile: output,
  logLevel: 'warning',
});
