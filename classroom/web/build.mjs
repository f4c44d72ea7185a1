// Bundles src/ into dist/: the two pages, their scripts (one bundle each, three.js inside) and the css.
// Run by `npm run build`; the server serves dist/ (or another directory given by --web-root).
import { build } from 'esbuild';
import { copyFileSync, mkdirSync, rmSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const src = join(here, 'src');
const dist = join(here, 'dist');

rmSync(dist, { recursive: true, force: true });
mkdirSync(dist, { recursive: true });

await build({
  entryPoints: {
    client: join(src, 'student', 'main.js'),
    teacher: join(src, 'teacher', 'main.js'),
  },
  outdir: dist,
  bundle: true,
  format: 'esm',
  target: ['chrome110', 'firefox115', 'safari16'],
  minify: process.argv.includes('--minify'),
  sourcemap: true,
  logLevel: 'warning',
});

for (const file of ['index.html', 'teacher.html', 'style.css']) {
  copyFileSync(join(src, file), join(dist, file));
}
console.log(`built ${dist}`);
