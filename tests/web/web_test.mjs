// The web build in a real browser (CTest label "web"): the site served on 127.0.0.1, opened in
// Debian's headless Chromium (SwiftShader's WebGL 2), driven by puppeteer-core.
//   node web_test.mjs SITE_DIR SLERPVIZ_EXE SOURCE_DIR OUT_DIR NODE_MODULES
// Checks, each a failure with a message when it does not hold:
//   1. the first frames come, and the canvas equals `slerpviz render` of the same scene and size
//      within the golden tolerance (measured below);
//   2. dragging the h slider changes h and moves the object;
//   3. a preset key changes the scene and the picture;
//   4. a lesson file from the file picker loads; a deck from the lessons menu opens;
//   5. a broken scene file shows its error in the page and changes nothing;
//   6. the S key and "save scene" give a PNG and a scene file as downloads;
//   7. without WebGL 2 the page says so;
//   8. the page's console has no errors or warnings throughout.
// The pictures compared are left in OUT_DIR.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { createRequire } from 'node:module';

const [siteDir, exe, sourceDir, outDir, nodeModules] = process.argv.slice(2);
// No site (./test.sh's web step builds it; it was skipped: no emscripten or chromium here):
// skipped, except under CI.
const chromium = process.env.SLERPVIZ_CHROMIUM || '/usr/bin/chromium';
for (const needed of [path.join(siteDir, 'slerpviz.wasm'), chromium, path.join(nodeModules, 'puppeteer-core')]) {
  if (!fs.existsSync(needed)) {
    console.log(`web test: ${needed} is missing (tests/web/build_site.sh builds the site and installs puppeteer-core; ./test.sh runs it)`);
    process.exit(process.env.CI ? 1 : 77);
  }
}
const require = createRequire(path.join(nodeModules, 'noop.js'));
const puppeteer = require('puppeteer-core');
const { PNG } = require('pngjs');

fs.mkdirSync(outDir, { recursive: true });
const failures = [];
function check(ok, what) {
  console.log((ok ? 'ok    ' : 'FAIL  ') + what);
  if (!ok) failures.push(what);
}

// ---- a static server for the site --------------------------------------------------------------
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm',
                '.data': 'application/octet-stream', '.svg': 'image/svg+xml' };
const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://127.0.0.1');
  const file = path.join(siteDir, url.pathname === '/' ? 'index.html' : path.normalize(url.pathname));
  if (!file.startsWith(siteDir) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    res.writeHead(404);
    res.end();
    return;
  }
  res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const base = `http://127.0.0.1:${server.address().port}/`;

// ---- images ------------------------------------------------------------------------------------
const readPng = (bytes) => PNG.sync.read(bytes);
// Mean channel difference (RGB) and the fraction of channels off by more than 96, over the
// rectangle r (default: all), as the window-vs-headless test measures.
function compare(a, b, r = { x0: 0, y0: 0, x1: a.width, y1: a.height }) {
  let sum = 0, over = 0, n = 0;
  for (let y = r.y0; y < r.y1; ++y)
    for (let x = r.x0; x < r.x1; ++x)
      for (let c = 0; c < 3; ++c) {
        const i = (y * a.width + x) * 4 + c;
        const d = Math.abs(a.data[i] - b.data[i]);
        sum += d;
        over += d > 96;
        ++n;
      }
  return { mean: sum / n, over: over / n };
}
function writeDiff(a, b, file) {
  const d = new PNG({ width: a.width, height: a.height });
  for (let i = 0; i < a.data.length; i += 4) {
    const v = Math.min(255, 4 * Math.max(...[0, 1, 2].map((c) => Math.abs(a.data[i + c] - b.data[i + c]))));
    d.data[i] = v; d.data[i + 1] = v; d.data[i + 2] = v; d.data[i + 3] = 255;
  }
  fs.writeFileSync(file, PNG.sync.write(d));
}

// ---- the browser -------------------------------------------------------------------------------
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: 'new',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--disable-background-networking', '--disable-component-update', '--disable-sync',
         '--no-first-run', '--disable-gpu-driver-bug-workarounds'],
});
const consoleProblems = [];
async function openPage(query, width = 1300, height = 800) {
  const page = await browser.newPage();
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warn' || m.type() === 'warning')
      consoleProblems.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => consoleProblems.push('page error: ' + e.message));
  page.on('requestfailed', (r) => consoleProblems.push('request failed: ' + r.url()));
  await page.setViewport({ width, height, deviceScaleFactor: 1 });
  await page.goto(base + query);
  await page.waitForFunction(() => window.slerpvizPage && window.slerpvizPage.framesDrawn >= 3,
                             { timeout: 90000 });
  return page;
}
const frames = (page) => page.evaluate(() => window.slerpvizPage.framesDrawn);
// Waits for n more frames than now: what was asked of the program has been drawn.
async function waitFrames(page, n = 3) {
  const now = await frames(page);
  await page.waitForFunction((f) => window.slerpvizPage.framesDrawn >= f, { timeout: 30000 }, now + n);
}
const scene = async (page) => JSON.parse(await page.evaluate(() => Module.ccall('slerpviz_web_scene', 'string', [], [])));
async function widget(page, name) {
  const r = await page.evaluate((n) => Module.ccall('slerpviz_web_widget', 'string', ['string'], [n]), name);
  if (!r) throw new Error(`the panels drew no widget "${name}"`);
  const [x0, y0, x1, y1] = r.split(' ').map(Number);
  const box = await (await page.$('#canvas')).boundingBox();
  return { x0: box.x + x0, y0: box.y + y0, x1: box.x + x1, y1: box.y + y1 };
}
async function canvasPng(page, file) {
  const bytes = await (await page.$('#canvas')).screenshot({ type: 'png' });
  if (file) fs.writeFileSync(path.join(outDir, file), bytes);
  return readPng(bytes);
}
const status = (page) => page.evaluate(() => ({
  text: document.getElementById('status').textContent,
  isError: document.getElementById('status').classList.contains('error'),
}));

try {
  // 1. The same picture as `slerpviz render`. Measured (SwiftShader in Chromium 156 against
  // llvmpipe, both without multisampling, default lesson at 1280x720): see README's web section.
  // Tolerances: those of the window-vs-headless test (mean 0.75 levels, 0.5 % of channels beyond
  // 96): a moved panel, a missing trace or another h moves several percent of the image.
  const lesson = 'lessons/default.json';
  const fixed = await openPage(`?scene=${lesson}&size=1280x720`);
  const webFixed = await canvasPng(fixed, 'web.png');
  check(webFixed.width === 1280 && webFixed.height === 720, `the canvas is 1280x720 (${webFixed.width}x${webFixed.height})`);
  execFileSync(exe, ['render', '--scene', path.join(sourceDir, 'assets', lesson), '--size', '1280x720',
                     '--msaa', '0', '--out', path.join(outDir, 'render.png')]);
  const ref = readPng(fs.readFileSync(path.join(outDir, 'render.png')));
  writeDiff(webFixed, ref, path.join(outDir, 'diff.png'));
  const d = compare(webFixed, ref);
  console.log(`      web vs render: mean ${d.mean.toFixed(3)} levels, ${(100 * d.over).toFixed(3)} % of channels > 96`);
  check(d.mean <= 0.75 && d.over <= 0.005, 'the page shows what `slerpviz render` draws');
  await fixed.close();


  // 2.-6. On a page that fills a larger window (the h slider is then in view, as on a laptop).
  const page = await openPage(`?scene=${lesson}`, 1400, 1100);
  const web = await canvasPng(page, 'web_large.png');
  // 2. The h slider, dragged from its left end to its middle: h changes, the object moves.
  const slider = await widget(page, 'h slider');
  const yMid = (slider.y0 + slider.y1) / 2;
  const h0 = (await scene(page)).h;
  const beforeDrag = await canvasPng(page);
  await page.mouse.move(slider.x0 + 4, yMid);
  await page.mouse.down();
  await page.mouse.move((slider.x0 + slider.x1) / 2 + 40, yMid, { steps: 8 });
  await page.mouse.up();
  await waitFrames(page);
  const h1 = (await scene(page)).h;
  const dragged = await canvasPng(page, 'dragged.png');
  // The object's room: the middle of the canvas (between the panels).
  const middle = { x0: Math.round(web.width * 0.35), y0: Math.round(web.height * 0.15),
                   x1: Math.round(web.width * 0.6), y1: Math.round(web.height * 0.6) };
  check(Math.abs(h1 - h0) > 0.05, `dragging the h slider changes h (${h0} -> ${h1})`);
  check(compare(dragged, beforeDrag, middle).over > 0.002, 'dragging the h slider moves the object');

  // 3. A preset key: preset 5 (p.q = 0, 180 degrees) changes the keys and the picture.
  await page.focus('#canvas');
  const before = await scene(page);
  await page.keyboard.press('5');
  await waitFrames(page);
  const after = await scene(page);
  const preset = await canvasPng(page, 'preset5.png');
  check(JSON.stringify(after.keys) !== JSON.stringify(before.keys), 'key 5 applies a preset (the keys change)');
  check(compare(preset, web).over > 0.01, 'key 5 changes the picture');

  // 4. A lesson file from the file picker, and a deck from the lessons menu.
  const picker = await page.$('#file');
  await picker.uploadFile(path.join(sourceDir, 'assets', 'lessons', 'q_vs_minus_q.json'));
  await page.waitForFunction(() => document.getElementById('status').textContent.includes('q_vs_minus_q'),
                             { timeout: 30000 });
  const loaded = await scene(page);
  const lessonFile = JSON.parse(fs.readFileSync(path.join(sourceDir, 'assets', 'lessons', 'q_vs_minus_q.json')));
  const st = await status(page);
  check(!st.isError && st.text.startsWith('loaded'), `the picked lesson loads ("${st.text}")`);
  check(loaded.h === lessonFile.h && loaded.keys.length === lessonFile.keys.length,
        `the picked lesson is the scene (h ${loaded.h}, ${loaded.keys.length} keys)`);
  await page.select('#lessons', '/share/slerpviz/lessons/lecture.json');
  await page.waitForFunction(() => document.getElementById('status').textContent.includes('lecture'),
                             { timeout: 30000 });
  check((await status(page)).text.includes('deck'), 'the lecture deck opens from the lessons menu');

  // 5. A broken scene file: its error in the page, the scene unchanged.
  await page.select('#lessons', '/share/slerpviz/lessons/default.json');
  await page.waitForFunction(() => document.getElementById('status').textContent.includes('default'),
                             { timeout: 30000 });
  await waitFrames(page);
  const good = await scene(page);
  const goodPicture = await canvasPng(page);
  const broken = path.join(outDir, 'broken_scene.json');
  fs.writeFileSync(broken, '{"format": "slerpviz-scene", "version": 1, "keys": [' +
                   '{"time": 0, "axis": [0, 0, 0], "angle_deg": 30}, {"time": 1, "axis": [0, 0, 1], "angle_deg": 90}]}');
  await picker.uploadFile(broken);
  await page.waitForFunction(() => document.getElementById('status').classList.contains('error'),
                             { timeout: 30000 });
  await waitFrames(page);
  const err = await status(page);
  check(err.text.includes('load failed') && err.text.includes('axis'), `the broken file's error is in the page ("${err.text}")`);
  check(JSON.stringify(await scene(page)) === JSON.stringify(good), 'the broken file changes nothing in the scene');
  check(compare(await canvasPng(page), goodPicture, middle).over === 0, 'the broken file changes nothing in the picture');

  // 6. Downloads: the S key's screenshot, "save scene".
  await page.focus('#canvas');
  const onPage = await canvasPng(page);
  await page.keyboard.press('s');
  await page.waitForFunction(() => window.slerpvizPage.downloads.some((d) => d.name.endsWith('.png')),
                             { timeout: 30000 });
  const shot = await page.evaluate(() => Array.from(window.slerpvizPage.downloads.find((d) => d.name.endsWith('.png')).bytes));
  fs.writeFileSync(path.join(outDir, 'downloaded.png'), Buffer.from(shot));
  const shotPng = readPng(Buffer.from(shot));
  console.log('      downloaded vs page (scene room): mean ' + compare(shotPng, onPage, middle).mean.toFixed(3));
  check(shotPng.width === web.width && shotPng.height === web.height,
        `the S key downloads a PNG of the canvas (${shotPng.width}x${shotPng.height})`);
  check(compare(shotPng, onPage, middle).mean < 0.5, 'the downloaded screenshot is the picture on the page');
  await page.click('#save');
  await page.waitForFunction(() => window.slerpvizPage.downloads.some((d) => d.name.endsWith('.json')),
                             { timeout: 30000 });
  const saved = JSON.parse(Buffer.from(await page.evaluate(
      () => Array.from(window.slerpvizPage.downloads.find((d) => d.name.endsWith('.json')).bytes))).toString());
  check(saved.format === 'slerpviz-scene' && saved.h === good.h, '"save scene" downloads the scene file');
  await page.close();

  // 7. A browser without WebGL 2: the page says so, and loads nothing else.
  const noGl = await puppeteer.launch({ executablePath: chromium, headless: 'new',
                                        args: ['--no-sandbox', '--disable-webgl', '--disable-3d-apis',
                                               '--disable-background-networking', '--no-first-run'] });
  const plain = await noGl.newPage();
  await plain.goto(base);
  const said = await plain.evaluate(() => document.getElementById('message').textContent);
  const programLoaded = await plain.evaluate(() => !!document.querySelector('script[src="slerpviz.js"]'));
  await noGl.close();
  check(said.includes("needs WebGL 2") && !programLoaded, `without WebGL 2 the page says so ("${said.slice(0, 40)}...")`);

  // 8. The console, all along.
  check(consoleProblems.length === 0, 'no console errors or warnings' +
        (consoleProblems.length ? ':\n        ' + consoleProblems.join('\n        ') : ''));
} catch (e) {
  failures.push(String(e && e.stack ? e.stack : e));
  console.log('FAIL  ' + e);
} finally {
  await browser.close();
  server.close();
}
if (failures.length) {
  console.log(`\n${failures.length} check(s) failed; pictures in ${outDir}`);
  process.exit(1);
}
console.log(`\nall checks passed; pictures in ${outDir}`);
