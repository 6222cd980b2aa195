// Drive the viewer in headless Chromium (the system's, through playwright-core) against a live service:
//   node viewer/test/viewer_check.mjs <service URL> <output folder> [robot]
// Loads /viewer, waits for the robot and the heat map, samples grasps, runs /plan and /motion, plays the
// trajectory, drops a MoveIt PlanningScene YAML and bad scene files, and writes screenshots plus result.json (page state, console
// errors, timings) into the output folder. The pytest test (tests/viewer/) asserts on them.
import { chromium } from 'playwright-core';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const [base, out, robot = 'panda'] = process.argv.slice(2);
if (!base || !out) {
  console.error('usage: viewer_check.mjs <service URL> <output folder> [robot]');
  process.exit(2);
}
mkdirSync(out, { recursive: true });
// MoveIt's frames: a table in front of the arm, turned 45 degrees about z, and a bin with three shapes
const MOVEIT_SCENE = `world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: {x: 0.5, y: 0.0, z: 0.05}, orientation: {x: 0, y: 0, z: 0.3826834, w: 0.9238795}}
      primitives: [{type: 1, dimensions: [0.4, 0.6, 0.05]}]
      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]
    - id: bin
      pose: {position: [0.4, -0.4, 0.2], orientation: [0, 0, 0, 1]}
      primitives: [{type: 3, dimensions: [0.2, 0.05]}, {type: 2, dimensions: [0.04]}]
      primitive_poses: [{position: [0, 0, 0]}, {position: [0, 0, 0.15]}]
      meshes:
        - vertices: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]
          triangles: [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]
      mesh_poses: [{position: [0.1, 0.1, 0]}]
`;
const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
const result = { console: [], pageErrors: [], failedRequests: [], steps: {} };
const browser = await chromium.launch({
  executablePath,
  headless: true,
  // WebGL 2 through SwiftShader (software): --use-angle is the switch that works on this Chromium
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const state = (page) => page.evaluate(() => ({ ...window.gmmgraspViewer }));
const step = async (name, fn) => {
  const t0 = Date.now();
  try {
    result.steps[name] = { ok: true, ...(await fn()), seconds: (Date.now() - t0) / 1000 };
  } catch (err) {
    result.steps[name] = { ok: false, error: String(err), seconds: (Date.now() - t0) / 1000 };
  }
};
try {
  const context = await browser.newContext({ viewport: { width: 1400, height: 860 } });
  const page = await context.newPage();
  let phase = 'happy';
  page.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'warning') {
      result.console.push({ phase, type: msg.type(), text: msg.text() });
    }
  });
  page.on('pageerror', (err) => result.pageErrors.push({ phase, text: String(err) }));
  page.on('requestfailed', (req) => result.failedRequests.push({ phase, url: req.url() }));

  // Warm-up: a first visit fills the browser's cache as a returning user's would be.
  await step('cold_load', async () => {
    await page.goto(`${base}/viewer?robot=${robot}`);
    await page.waitForFunction(() => window.gmmgraspViewer?.robotLoaded && window.gmmgraspViewer.voxelsShown > 0, null, { timeout: 90_000 });
    return { state: await state(page) };
  });
  await step('load', async () => {
    const t0 = Date.now();
    await page.reload();
    await page.waitForFunction(() => window.gmmgraspViewer?.robotLoaded, null, { timeout: 60_000 });
    const robotSeconds = (Date.now() - t0) / 1000;
    await page.waitForFunction(() => window.gmmgraspViewer.voxelsShown > 0, null, { timeout: 60_000 });
    const heatSeconds = (Date.now() - t0) / 1000;
    // responsive with every voxel drawn: orbit the camera with the mouse for about a second and count
    // the frames the page drew meanwhile
    const box = await page.locator('#view canvas').boundingBox();
    const cx = box.x + box.width / 2;
    const cy = box.y + box.height / 2;
    const frames0 = (await state(page)).framesRendered;
    const o0 = Date.now();
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    for (let i = 1; i <= 20; i += 1) {
      await page.mouse.move(cx + 6 * i, cy + 2 * i);
      await page.waitForTimeout(50);
    }
    await page.mouse.up();
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const orbitSeconds = (Date.now() - o0) / 1000;
    const fps = ((await state(page)).framesRendered - frames0) / orbitSeconds;
    await page.screenshot({ path: join(out, 'viewer-table.png') });
    return { robotSeconds, heatSeconds, fps, orbitSeconds, state: await state(page) };
  });
  await step('slice', async () => {
    await page.selectOption('#heat-mode', 'down');
    await page.check('#slice-layer');
    await page.locator('#slice').fill('450');
    await page.waitForFunction(() => window.gmmgraspViewer.busy === 0 && window.gmmgraspViewer.voxelsShown > 0, null, { timeout: 60_000 });
    await page.screenshot({ path: join(out, 'viewer-slice.png') });
    const s = await state(page);
    await page.uncheck('#slice-layer');
    await page.locator('#slice').fill('1000');
    return { state: s, status: await page.textContent('#heat-status') };
  });
  await step('grasps', async () => {
    await page.selectOption('#heat-mode', 'none'); // the table would hide the glyphs
    await page.fill('#grasp-n', '30');
    await page.click('#grasps');
    await page.waitForFunction(() => window.gmmgraspViewer.busy === 0 && window.gmmgraspViewer.graspGlyphs > 0, null, { timeout: 60_000 });
    await page.screenshot({ path: join(out, 'viewer-grasps.png') });
    const grasped = { state: await state(page), status: await page.textContent('#grasp-status') };
    // the README's picture: the grasps over one layer of the table through the object
    await page.selectOption('#heat-mode', 'r_v');
    await page.check('#slice-layer');
    await page.locator('#slice').fill('420');
    await page.waitForFunction(() => window.gmmgraspViewer.voxelsShown > 0, null, { timeout: 60_000 });
    await page.screenshot({ path: join(out, 'viewer-overview.png') });
    await page.selectOption('#heat-mode', 'none');
    return grasped;
  });
  await step('plan', async () => {
    await page.setInputFiles('#scene-file', {
      name: 'table.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify({ obstacles: [
        { type: 'box', name: 'table', pose: { position: { x: 0.5, y: 0, z: 0.12 }, orientation: { x: 0, y: 0, z: 0, w: 1 } }, size: { x: 0.4, y: 0.6, z: 0.1 } },
      ] })),
    });
    await page.waitForFunction(() => window.gmmgraspViewer.obstacles.length === 1, null, { timeout: 10_000 });
    await page.click('#plan');
    // read "playing" in the same poll that sees the answer: a short trajectory may be over by the next
    const seen = await page.waitForFunction(() => {
      const s = window.gmmgraspViewer;
      return s.lastPlan !== null && s.busy === 0 && { playing: s.trajectoryPlaying };
    }, null, { timeout: 60_000 });
    const playing = (await seen.jsonValue()).playing;
    const planned = await state(page);
    if (planned.lastPlan.success) {
      await page.waitForFunction(() => window.gmmgraspViewer.trajectoryFramesDrawn > 1 && !window.gmmgraspViewer.trajectoryPlaying, null, { timeout: 30_000 });
    }
    await page.screenshot({ path: join(out, 'viewer-plan.png') });
    await page.waitForFunction(() => !window.gmmgraspViewer.trajectoryPlaying, null, { timeout: 30_000 });
    return { state: await state(page), playingWhileChecked: playing, status: await page.textContent('#plan-status') };
  });
  await step('motion', async () => {
    await page.evaluate(() => {
      window.gmmgraspViewer.lastPlan = null;
    });
    const slider = page.locator('input[type=range][id^="joint-"]').first();
    await slider.fill('0.6');
    await page.click('#motion');
    await page.waitForFunction(() => window.gmmgraspViewer.lastPlan !== null && window.gmmgraspViewer.busy === 0, null, { timeout: 60_000 });
    const s = await state(page);
    if (s.lastPlan.success) await page.waitForFunction(() => window.gmmgraspViewer.trajectoryFramesDrawn > 1 && !window.gmmgraspViewer.trajectoryPlaying, null, { timeout: 30_000 });
    return { state: await state(page), status: await page.textContent('#plan-status') };
  });
  await step('moveit_scene', async () => {
    // A MoveIt PlanningScene YAML (box, cylinder, sphere, mesh; an object pose and shape poses)
    await page.setInputFiles('#scene-file', { name: 'scene.yaml', mimeType: 'application/yaml', buffer: Buffer.from(MOVEIT_SCENE) });
    await page.waitForFunction(() => window.gmmgraspViewer.obstacles.length === 4, null, { timeout: 10_000 });
    await page.screenshot({ path: join(out, 'viewer-moveit-scene.png') });
    return { state: await state(page), status: await page.textContent('#scene-status') };
  });
  phase = 'bad-input';
  await step('bad_scene', async () => {
    // A box with a negative edge: the service's 422 problem detail must be shown.
    await page.setInputFiles('#scene-file', {
      name: 'bad.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify([{ type: 'box', pose: { position: { x: 0.5, y: 0, z: 0.1 }, orientation: { x: 0, y: 0, z: 0, w: 1 } }, size: { x: -1, y: 0.2, z: 0.2 } }])),
    });
    await page.waitForFunction(() => window.gmmgraspViewer.obstacles.length === 1, null, { timeout: 10_000 });
    await page.click('#plan');
    await page.waitForFunction(() => window.gmmgraspViewer.lastProblem !== null && window.gmmgraspViewer.busy === 0, null, { timeout: 60_000 });
    await page.screenshot({ path: join(out, 'viewer-bad-scene.png') });
    return { state: await state(page), problemText: await page.textContent('#problem'), problemVisible: await page.isVisible('#problem') };
  });
  await step('not_json', async () => {
    await page.setInputFiles('#scene-file', { name: 'scene.json', mimeType: 'application/json', buffer: Buffer.from('{"obstacles": [') });
    await page.waitForFunction(() => window.gmmgraspViewer.lastProblem !== null, null, { timeout: 10_000 });
    return { state: await state(page), problemText: await page.textContent('#problem') };
  });
  await step('not_yaml', async () => {
    await page.evaluate(() => {
      window.gmmgraspViewer.lastProblem = null;
    });
    await page.setInputFiles('#scene-file', { name: 'scene.yaml', mimeType: 'application/yaml', buffer: Buffer.from('world:\n  collision_objects: [{id: a,\n') });
    await page.waitForFunction(() => window.gmmgraspViewer.lastProblem !== null, null, { timeout: 10_000 });
    return { state: await state(page), problemText: await page.textContent('#problem'), problemVisible: await page.isVisible('#problem') };
  });
  await step('unreachable', async () => {
    await page.setInputFiles('#scene-file', { name: 'empty.json', mimeType: 'application/json', buffer: Buffer.from('[]') });
    await page.fill('#obj-x', '3.0');
    await page.click('#plan');
    await page.waitForFunction(() => window.gmmgraspViewer.lastPlan !== null && window.gmmgraspViewer.busy === 0 && window.gmmgraspViewer.lastProblem !== null, null, { timeout: 60_000 });
    await page.screenshot({ path: join(out, 'viewer-unreachable.png') });
    return { state: await state(page), problemText: await page.textContent('#problem') };
  });
} finally {
  await browser.close();
  writeFileSync(join(out, 'result.json'), JSON.stringify(result, null, 2));
}
