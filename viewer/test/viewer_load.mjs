// Time the viewer's page load in headless Chromium (the system's, through playwright-core):
//   node viewer/test/viewer_load.mjs <service URL> <loads> [robot] [collision]
// One untimed visit fills the browser cache, then <loads> reloads of a warm page are timed: to the
// robot drawn (URDF and meshes loaded) and to the full heat map drawn; then one second of orbiting with
// the mouse counts the frames drawn with every voxel shown. Prints one JSON object.
import { chromium } from 'playwright-core';

const [base, loadsArg = '5', robot = 'panda', meshes = 'collision'] = process.argv.slice(2);
const loads = Number(loadsArg);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const out = { robot, meshes, loads: [], errors: [] };
try {
  const page = await (await browser.newContext({ viewport: { width: 1400, height: 860 } })).newPage();
  page.on('console', (m) => m.type() === 'error' && out.errors.push(m.text()));
  const url = `${base}/viewer?robot=${robot}${meshes === 'visual' ? '&meshes=visual' : ''}`;
  const ready = () => window.gmmgraspViewer?.robotLoaded;
  const heat = () => window.gmmgraspViewer?.voxelsShown > 0;
  await page.goto(url);
  await page.waitForFunction(heat, null, { timeout: 120_000 });
  for (let i = 0; i < loads; i += 1) {
    const t0 = Date.now();
    await page.reload();
    await page.waitForFunction(ready, null, { timeout: 120_000, polling: 20 });
    const robotSeconds = (Date.now() - t0) / 1000;
    await page.waitForFunction(heat, null, { timeout: 120_000, polling: 20 });
    out.loads.push({ robotSeconds, heatSeconds: (Date.now() - t0) / 1000 });
  }
  const s = await page.evaluate(() => ({ ...window.gmmgraspViewer }));
  out.voxelsShown = s.voxelsShown;
  const box = await page.locator('#view canvas').boundingBox();
  const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
  const f0 = s.framesRendered;
  const t0 = Date.now();
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  for (let i = 1; i <= 20; i += 1) {
    await page.mouse.move(cx + 6 * i, cy + 2 * i);
    await page.waitForTimeout(50);
  }
  await page.mouse.up();
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const seconds = (Date.now() - t0) / 1000;
  out.orbit = { seconds, frames: (await page.evaluate(() => window.gmmgraspViewer.framesRendered)) - f0 };
  out.orbit.fps = out.orbit.frames / seconds;
} finally {
  await browser.close();
}
console.log(JSON.stringify(out));
