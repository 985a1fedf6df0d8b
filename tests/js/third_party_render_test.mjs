// The glTF as a third-party renderer shows it: `node third_party_render_test.mjs UNFURL WORKDIR`.
// Writes the cone's geodesic development with a 10 mm checker as a .glb (--gltf-layout both), renders
// its pattern scene with three.js (view_gltf.html) in Debian's headless chromium (software WebGL) and
// the same view with `unfurl render --view pattern`, measures the checker square in pixels in both
// (checker_square.mjs) and asserts that each is the true size, 10 mm at the view's scale (the image
// width over 1.1 times the pattern's width in the file: both frame it with a 5% margin each side), within
// 2%, and that they agree with each other within 2%; and that the lit material is not black (light
// squares' mean luminance above 150 of 255). Exit 77 (skip) when chromium or npm three is missing.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { decodePng, measure } from './checker_square.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const [unfurl, workArg] = process.argv.slice(2);
const work = resolve(workArg);
mkdirSync(work, { recursive: true });
const chromium = ['/usr/bin/chromium', '/usr/bin/chromium-browser'].find((p) => existsSync(p));
if (!chromium) { console.log('SKIP: Debian\'s chromium is not installed (setup.sh)'); process.exit(77); }
if (!existsSync(join(here, 'node_modules/three/build/three.module.js'))) {
  console.log('SKIP: npm three is not installed in tests/js (setup.sh)'); process.exit(77);
}
const W = 300, H = 720, square = 10;
const run = (cmd, args) => execFileSync(cmd, args, { stdio: ['ignore', 'pipe', 'pipe'], timeout: 60000 }).toString();
const glb = join(work, 'cone.glb'), ours = join(work, 'unfurl_pattern.png'), theirs = join(work, 'three_pattern.png');
const common = ['cone', '--method', 'geodesic', '--texture', `checker:${square}`, '--quiet'];
run(unfurl, ['flatten', ...common, '--gltf-layout', 'both', '--out', glb]);
run(unfurl, ['render', ...common, '--view', 'pattern', '--size', `${W}x${H}`, '--out', ours]);
const page = `file://${join(here, 'view_gltf.html')}?file=${encodeURIComponent('file://' + glb)}&w=${W}&h=${H}&scene=1`;
run(chromium, ['--headless=new', '--no-sandbox', '--allow-file-access-from-files', '--use-gl=angle',
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader', `--window-size=${W},${H}`,
  '--virtual-time-budget=5000', `--screenshot=${theirs}`, page]);

// The pattern's width in the file: the POSITION bounds of the meshes of scene 1 ("pattern"), in metres.
const bytes = readFileSync(glb), json = JSON.parse(bytes.toString('utf8', 20, 20 + bytes.readUInt32LE(12)));
let x0 = Infinity, x1 = -Infinity;
for (const n of json.scenes[1].nodes)
  for (const p of json.meshes[json.nodes[n].mesh].primitives) {
    const a = json.accessors[p.attributes.POSITION];
    x0 = Math.min(x0, a.min[0]); x1 = Math.max(x1, a.max[0]);
  }
const expected = square * W / (1.1 * (x1 - x0) * 1000);
const a = measure(decodePng(readFileSync(ours))), b = measure(decodePng(readFileSync(theirs)));
console.log(`checker square: expected ${expected.toFixed(3)} px, unfurl render ${a.square_px.toFixed(3)} px, ` +
            `three.js ${b.square_px.toFixed(3)} px; three.js light squares' luminance ${b.light_mean.toFixed(1)}`);
const failures = [];
const near = (v, w, what) => { if (!(Math.abs(v - w) <= 0.02 * w)) failures.push(`${what}: ${v} px, want ${w} within 2%`); };
near(a.square_px, expected, 'unfurl render square');
near(b.square_px, expected, 'three.js square');
near(b.square_px, a.square_px, 'three.js square against unfurl render\'s');
if (!(b.light_mean > 150)) failures.push(`three.js light squares are dark (luminance ${b.light_mean}): normals or material wrong`);
for (const f of failures) console.log('FAIL ' + f);
process.exit(failures.length ? 1 : 0);
