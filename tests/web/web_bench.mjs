// Frames per second of the web page in headless Chromium (SwiftShader: WebGL 2 on the CPU), at
// 1920x1080 with the panels, h playing; and the site's download size, gzipped. Not a test: the
// figures go in README.
//   node web_bench.mjs SITE_DIR NODE_MODULES [SECONDS]
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import zlib from 'node:zlib';
import { createRequire } from 'node:module';

const [siteDir, nodeModules, seconds = '10'] = process.argv.slice(2);
const puppeteer = createRequire(path.resolve(nodeModules, 'noop.js'))('puppeteer-core');

let raw = 0, gzipped = 0;
for (const f of ['index.html', 'page.js', 'slerpviz.js', 'slerpviz.wasm', 'slerpviz.data']) {
  const bytes = fs.readFileSync(path.join(siteDir, f));
  raw += bytes.length;
  gzipped += zlib.gzipSync(bytes, { level: 9 }).length;
}
console.log(`site: ${(raw / 1048576).toFixed(2)} MiB, gzipped ${(gzipped / 1048576).toFixed(2)} MiB`);

const server = http.createServer((req, res) => {
  const file = path.join(siteDir, new URL(req.url, 'http://x').pathname.replace(/^\/$/, '/index.html'));
  if (!fs.existsSync(file)) { res.writeHead(404); res.end(); return; }
  const type = file.endsWith('.wasm') ? 'application/wasm' : file.endsWith('.js') ? 'text/javascript' : 'text/html';
  res.writeHead(200, { 'Content-Type': type });
  fs.createReadStream(file).pipe(res);
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const browser = await puppeteer.launch({
  executablePath: '/usr/bin/chromium', headless: 'new',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
});
const page = await browser.newPage();
await page.setViewport({ width: 1940, height: 1140, deviceScaleFactor: 1 });
await page.goto(`http://127.0.0.1:${server.address().port}/?scene=lessons/default.json&size=1920x1080`);
await page.waitForFunction(() => window.slerpvizPage && window.slerpvizPage.framesDrawn >= 3, { timeout: 90000 });
await page.focus('#canvas');
await page.keyboard.press('Space'); // play
await new Promise((r) => setTimeout(r, 2000));
const f0 = await page.evaluate(() => window.slerpvizPage.framesDrawn);
const t0 = Date.now();
await new Promise((r) => setTimeout(r, Number(seconds) * 1000));
const f1 = await page.evaluate(() => window.slerpvizPage.framesDrawn);
const playing = await page.evaluate(() => JSON.parse(Module.ccall('slerpviz_web_scene', 'string', [], [])).h);
console.log(`1920x1080, panels, h playing (h now ${playing}): ${((f1 - f0) / ((Date.now() - t0) / 1000)).toFixed(1)} frames per second`);
await browser.close();
server.close();
