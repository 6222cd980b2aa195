// The gmmgrasp browser viewer. It is a client of the public HTTP API like any other: every number it
// draws comes from /v1 (robot info, URDF and meshes, voxels, reachability, grasps, plan, motion).
// Frames: the scene is the robot's base frame, z up (camera.up = +z), metres; quaternions (x, y, z, w).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import URDFLoader from 'urdf-loader';
import { viridis } from './colormap.js';
import { parseSceneText, obstacleObject } from './scene.js';

const $ = (id) => document.getElementById(id);

// Everything a test (or a curious user, from the console) may want to read about the page.
const state = {
  robot: null,
  robotLoaded: false,
  robotLoadSeconds: null,
  voxelCount: 0,
  voxelsShown: 0,
  graspGlyphs: 0,
  obstacles: [],
  obstaclesDrawn: 0,
  trajectoryPoints: 0,
  trajectoryPlaying: false,
  trajectoryFramesDrawn: 0,
  lastProblem: null,
  lastPlan: null,
  busy: 0,
  framesRendered: 0,
};
window.gmmgraspViewer = state;

// ------------------------------------------------------------------------------------------ HTTP

class ProblemError extends Error {
  constructor(status, problem) {
    super(problem && problem.detail ? problem.detail : `HTTP ${status}`);
    this.status = status;
    this.problem = problem;
  }
}

function authHeaders() {
  const key = $('apikey').value.trim();
  if (key) localStorage.setItem('gmmgrasp.apikey', key);
  return key ? { authorization: `Bearer ${key}` } : {};
}

async function api(method, path, body) {
  const headers = { accept: 'application/json, application/problem+json', ...authHeaders() };
  if (body !== undefined) headers['content-type'] = 'application/json';
  let r;
  try {
    r = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  } catch (err) {
    throw new ProblemError(0, { title: 'Service unreachable', detail: String(err) });
  }
  const type = r.headers.get('content-type') || '';
  const data = type.includes('json') ? await r.json() : await r.text();
  if (!r.ok) {
    throw new ProblemError(r.status, typeof data === 'object' ? data : { title: `HTTP ${r.status}`, detail: data });
  }
  return data;
}

function showProblem(err, what) {
  const box = $('problem');
  const p = err && err.problem ? err.problem : { title: 'Error', detail: String(err) };
  state.lastProblem = { what, status: err.status ?? null, ...p };
  box.replaceChildren();
  const h = document.createElement('h3');
  const status = err.status && err.status !== 200 ? ` (${err.status})` : '';
  h.textContent = `${what}: ${p.title || 'failed'}${status}`;
  const detail = document.createElement('div');
  detail.className = 'detail';
  detail.textContent = p.detail || '';
  box.append(h, detail);
  if (Array.isArray(p.errors) && p.errors.length) {
    const pre = document.createElement('pre');
    pre.textContent = p.errors.slice(0, 8).map((e) => `${e.pointer ?? ''} ${e.detail ?? e.message ?? ''}`).join('\n');
    box.append(pre);
  }
  if (p.type) {
    const t = document.createElement('div');
    t.textContent = p.type;
    box.append(t);
  }
  box.classList.remove('hidden');
}

function clearProblem() {
  state.lastProblem = null;
  $('problem').classList.add('hidden');
}

async function busy(fn) {
  state.busy += 1;
  try {
    return await fn();
  } finally {
    state.busy -= 1;
  }
}

// What the first view needs is asked for before the WebGL context exists: creating one on a software GL
// takes about a second, the requests take milliseconds, so they overlap. Each prefetched answer is used
// once; later loads (another robot) go to the network as usual.
const prefetch = new Map();

function prefetched(path, as = 'json') {
  const hit = prefetch.get(path);
  prefetch.delete(path);
  if (hit) return hit;
  return as === 'text' ? apiText(path) : api('GET', path);
}

async function apiText(path) {
  const r = await fetch(path, { headers: authHeaders() });
  if (!r.ok) {
    const type = r.headers.get('content-type') || '';
    throw new ProblemError(r.status, type.includes('json') ? await r.json() : { detail: await r.text() });
  }
  return r.text();
}

$('apikey').value = localStorage.getItem('gmmgrasp.apikey') || '';
{
  const wanted = new URLSearchParams(window.location.search).get('robot');
  const keep = (p) => p.catch(() => undefined); // an error is met again when the answer is used
  const list = api('GET', '/v1/robots');
  keep(list);
  prefetch.set('/v1/robots', list);
  if (wanted && /^[a-z][a-z0-9_]{0,63}$/.test(wanted)) {
    for (const [path, as] of [[`/v1/robots/${wanted}`], [`/v1/robots/${wanted}/model/urdf`, 'text'], [`/v1/robots/${wanted}/voxels`]]) {
      const p = as === 'text' ? apiText(path) : api('GET', path);
      keep(p);
      prefetch.set(path, p);
    }
  }
}

// ------------------------------------------------------------------------------------------ 3-D

const view = $("view");
// No MSAA and at most 1.5 device pixels per CSS pixel: on a software GL (SwiftShader, headless) every
// pixel costs CPU time, and a voxel cloud needs no antialiasing.
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 1.5));
renderer.localClippingEnabled = true;
view.append(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xeef1f5);
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
camera.up.set(0, 0, 1);
camera.position.set(1.9, -1.5, 1.3);
const orbit = new OrbitControls(camera, renderer.domElement);
orbit.target.set(0.2, 0, 0.35);
orbit.update();
// Frames are drawn on demand (a change, a drag, a playing trajectory), never in an idle loop: the page
// stays responsive however slow one frame of the full table is on the machine's GL.
let frameRequested = false;
function requestRender() {
  if (frameRequested) return;
  frameRequested = true;
  requestAnimationFrame(animate);
}
orbit.addEventListener('change', requestRender);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(2, -1, 3);
scene.add(sun);
const grid = new THREE.GridHelper(2, 20, 0x98a2b3, 0xc8ced8);
grid.rotation.x = Math.PI / 2;
scene.add(grid);
scene.add(new THREE.AxesHelper(0.2));

function resize() {
  const w = view.clientWidth;
  const h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
  requestRender();
}
window.addEventListener('resize', resize);
resize();

function poseToMatrix(pose) {
  const p = pose.position;
  const q = pose.orientation;
  return new THREE.Matrix4().compose(
    new THREE.Vector3(p.x, p.y, p.z),
    new THREE.Quaternion(q.x, q.y, q.z, q.w).normalize(),
    new THREE.Vector3(1, 1, 1),
  );
}

// ------------------------------------------------------------------------------------------ robot

let robotInfo = null;
let robotModel = null;
let robotRoot = null; // holds the URDF so that the robot's base frame sits at the scene's origin

function jointValues() {
  return robotInfo.joints.map((j) => Number($(`joint-${j.name}`).value));
}

function setConfiguration(q, { sliders = true } = {}) {
  if (!robotModel) return;
  robotInfo.joint_names.forEach((name, i) => {
    robotModel.setJointValue(name, q[i]);
    if (sliders) {
      $(`joint-${name}`).value = q[i];
      $(`joint-${name}-value`).textContent = q[i].toFixed(2);
    }
  });
  requestRender();
}

function buildJointSliders() {
  const box = $('joints');
  box.replaceChildren();
  for (const j of robotInfo.joints) {
    const row = document.createElement('div');
    row.className = 'joint';
    const name = document.createElement('span');
    name.className = 'name';
    name.textContent = j.name;
    name.title = `${j.name}: [${j.lower.toFixed(2)}, ${j.upper.toFixed(2)}] rad`;
    const slider = document.createElement('input');
    Object.assign(slider, { type: 'range', id: `joint-${j.name}`, min: j.lower, max: j.upper, step: 0.01, value: j.home });
    const value = document.createElement('span');
    value.className = 'value';
    value.id = `joint-${j.name}-value`;
    value.textContent = j.home.toFixed(2);
    slider.addEventListener('input', () => {
      stopTrajectory();
      robotModel?.setJointValue(j.name, Number(slider.value));
      requestRender();
      value.textContent = Number(slider.value).toFixed(2);
    });
    row.append(name, slider, value);
    box.append(row);
  }
}

function meshLoader(path, manager, material, done) {
  const headers = authHeaders();
  const withHeaders = (loader) => {
    loader.setRequestHeader(headers);
    return loader;
  };
  if (/\.stl$/i.test(path)) {
    withHeaders(new STLLoader(manager)).load(
      path,
      (geom) => done(new THREE.Mesh(geom, material || new THREE.MeshPhongMaterial({ color: 0xb8bec8 }))),
      null,
      (err) => done(null, err),
    );
  } else if (/\.dae$/i.test(path)) {
    withHeaders(new ColladaLoader(manager)).load(path, (dae) => done(dae.scene), null, (err) => done(null, err));
  } else {
    done(null, new Error(`no loader for ${path}`));
  }
}

async function loadRobot(name) {
  const t0 = performance.now();
  state.robotLoaded = false;
  $('robot-status').textContent = `loading ${name}…`;
  document.body.dataset.state = 'loading';
  robotInfo = await prefetched(`/v1/robots/${name}`);
  state.robot = name;
  buildJointSliders();
  if (robotRoot) scene.remove(robotRoot);
  const base = `/v1/robots/${name}/model`;
  const manager = new THREE.LoadingManager();
  const loader = new URDFLoader(manager);
  const collision = !$('visual-meshes').checked;
  loader.parseVisual = !collision;
  loader.parseCollision = collision;
  loader.packages = (pkg) => `${base}/files/${pkg}`;
  loader.fetchOptions = { headers: authHeaders() };
  loader.loadMeshCb = meshLoader;
  const meshesDone = new Promise((resolve, reject) => {
    manager.onLoad = resolve;
    manager.onError = (url) => reject(new ProblemError(0, { title: 'Mesh failed to load', detail: url }));
  });
  const model = loader.parse(await prefetched(`${base}/urdf`, 'text'));
  await meshesDone;
  if (collision) {
    model.traverse((c) => {
      if (c.isURDFCollider) {
        c.visible = true;
        c.traverse((m) => {
          if (m.isMesh) m.material = new THREE.MeshPhongMaterial({ color: 0xb8bec8 });
        });
      }
    });
  }
  robotModel = model;
  robotRoot = new THREE.Group();
  robotRoot.add(model);
  scene.add(robotRoot);
  setConfiguration(robotInfo.joints.map((j) => j.home));
  // The API's poses are in the spec's base frame, which need not be the URDF's root link.
  model.updateMatrixWorld(true);
  const baseLink = model.links[robotInfo.base_frame] || model.frames?.[robotInfo.base_frame];
  if (baseLink) robotRoot.applyMatrix4(baseLink.matrixWorld.clone().invert());
  state.robotLoaded = true;
  state.robotLoadSeconds = (performance.now() - t0) / 1000;
  const meshes = collision ? 'collision' : 'visual';
  $('robot-status').textContent =
    `${robotInfo.name}: ${robotInfo.dof} joints, ${meshes} meshes, loaded in ${state.robotLoadSeconds.toFixed(2)} s`;
  document.body.dataset.state = 'ready';
}

// ------------------------------------------------------------------------------------------ heat map

let voxels = null; // the /voxels answer
let voxelProbability = new Map(); // heat mode -> Float32Array of P per voxel (from /reachability)
let heatMesh = null;

// Orientations of the TCP for the "P" heat modes, (x, y, z, w): the TCP's z axis is its approach.
const HEAT_ORIENTATIONS = {
  down: { x: 1, y: 0, z: 0, w: 0 }, // z_tcp = -z_base
  forward: { x: 0, y: Math.SQRT1_2, z: 0, w: Math.SQRT1_2 }, // z_tcp = +x_base
  side: { x: -Math.SQRT1_2, y: 0, z: 0, w: Math.SQRT1_2 }, // z_tcp = +y_base
};

function voxelCenters() {
  const { nx, ny, nz, resolution: res, origin } = voxels;
  const n = voxels.voxels.length;
  const c = new Float32Array(3 * n);
  for (let i = 0; i < n; i += 1) {
    const flat = voxels.voxels[i];
    const iz = flat % nz;
    const iy = Math.floor(flat / nz) % ny;
    const ix = Math.floor(flat / (ny * nz));
    c[3 * i] = origin.x + (ix + 0.5) * res;
    c[3 * i + 1] = origin.y + (iy + 0.5) * res;
    c[3 * i + 2] = origin.z + (iz + 0.5) * res;
  }
  void nx;
  return c;
}

let centers = null;

async function loadVoxels() {
  try {
    voxels = await prefetched(`/v1/robots/${state.robot}/voxels`);
  } catch (err) {
    voxels = null;
    $('heat-status').textContent = err.status === 409 ? 'this robot is served without a table' : '';
    if (err.status !== 409) showProblem(err, 'voxels');
    return;
  }
  voxelProbability = new Map();
  centers = voxelCenters();
  state.voxelCount = voxels.voxels.length;
  await drawHeat();
}

async function probabilities(mode) {
  if (voxelProbability.has(mode)) return voxelProbability.get(mode);
  const q = HEAT_ORIENTATIONS[mode];
  const n = voxels.voxels.length;
  const out = new Float32Array(n);
  const batch = 5000; // well under the service's max_poses_per_request (10 000 by default)
  for (let s = 0; s < n; s += batch) {
    const poses = [];
    for (let i = s; i < Math.min(n, s + batch); i += 1) {
      poses.push({ position: { x: centers[3 * i], y: centers[3 * i + 1], z: centers[3 * i + 2] }, orientation: q });
    }
    const r = await api('POST', `/v1/robots/${state.robot}/reachability`, { poses });
    out.set(r.probability, s);
  }
  voxelProbability.set(mode, out);
  return out;
}

async function drawHeat() {
  if (heatMesh) {
    scene.remove(heatMesh);
    heatMesh.geometry.dispose();
    heatMesh = null;
  }
  state.voxelsShown = 0;
  requestRender();
  const mode = $('heat-mode').value;
  if (!voxels || mode === 'none') {
    $('heat-status').textContent = voxels ? 'hidden' : $('heat-status').textContent;
    return;
  }
  const n = voxels.voxels.length;
  let values;
  let vmax = 1;
  if (mode === 'r_v') values = voxels.r_v;
  else if (mode === 'attempts') {
    values = voxels.attempts;
    vmax = voxels.max_attempts || Math.max(...values);
  } else {
    $('heat-status').textContent = 'asking /reachability for every voxel…';
    values = await busy(() => probabilities(mode));
  }
  $('legend-max').textContent = String(vmax);
  const axis = { x: 0, y: 1, z: 2 }[$('slice-axis').value];
  const lo = Math.min(...axisValues(axis));
  const hi = Math.max(...axisValues(axis));
  const at = lo + (hi - lo) * (Number($('slice').value) / 1000);
  const layer = $('slice-layer').checked;
  const half = voxels.resolution / 2;
  $('slice-value').textContent = `${$('slice-axis').value} = ${at.toFixed(3)} m`;
  const keep = [];
  for (let i = 0; i < n; i += 1) {
    const onAttempts = mode === 'attempts';
    if (!onAttempts && !(values[i] > 0)) continue; // unreachable voxels stay transparent
    const c = centers[3 * i + axis];
    if (layer ? Math.abs(c - at) > half : c > at + half) continue;
    keep.push(i);
  }
  // One point sprite per voxel, sized to the voxel in world units: a few bytes per voxel on the GPU, and
  // cheap on a software GL where 28 k instanced boxes (12 triangles each, blended) are not.
  const pos = new Float32Array(3 * keep.length);
  const col = new Float32Array(3 * keep.length);
  keep.forEach((i, k) => {
    pos.set([centers[3 * i], centers[3 * i + 1], centers[3 * i + 2]], 3 * k);
    col.set(viridis(Math.min(1, values[i] / vmax)), 3 * k);
  });
  const geom = new THREE.BufferGeometry();
  geom.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geom.setAttribute('color', new THREE.BufferAttribute(col, 3));
  const mat = new THREE.PointsMaterial({
    size: voxels.resolution * (layer ? 0.95 : 0.45),
    sizeAttenuation: true,
    vertexColors: true,
    transparent: !layer,
    opacity: layer ? 1 : 0.5,
    depthWrite: layer,
  });
  heatMesh = new THREE.Points(geom, mat);
  scene.add(heatMesh);
  requestRender();
  state.voxelsShown = keep.length;
  $('heat-status').textContent = `${keep.length} of ${n} sampled voxels shown`;
}

function axisValues(axis) {
  const out = [];
  for (let i = axis; i < centers.length; i += 3) out.push(centers[i]);
  return out;
}

// ------------------------------------------------------------------------------------------ object

const objectGroup = new THREE.Group();
scene.add(objectGroup);
const objectMaterial = new THREE.MeshPhongMaterial({ color: 0xe07b39, transparent: true, opacity: 0.85 });
let objectMesh = null;
const transform = new TransformControls(camera, renderer.domElement);
transform.setSize(0.6);
transform.addEventListener('dragging-changed', (e) => {
  orbit.enabled = !e.value;
});
transform.addEventListener('change', requestRender);
transform.addEventListener('objectChange', () => {
  $('obj-x').value = objectGroup.position.x.toFixed(3);
  $('obj-y').value = objectGroup.position.y.toFixed(3);
  $('obj-z').value = objectGroup.position.z.toFixed(3);
});
scene.add(transform.getHelper ? transform.getHelper() : transform);
transform.attach(objectGroup);

function objectTemplate() {
  if ($('obj-type').value === 'cylinder') {
    return { type: 'cylinder', radius: Number($('obj-radius').value), height: Number($('obj-height').value) };
  }
  return { type: 'box', size_x: Number($('obj-sx').value), size_y: Number($('obj-sy').value), size_z: Number($('obj-sz').value) };
}

function objectPose() {
  const yaw = (Number($('obj-yaw').value) * Math.PI) / 180;
  return {
    position: { x: Number($('obj-x').value), y: Number($('obj-y').value), z: Number($('obj-z').value) },
    orientation: { x: 0, y: 0, z: Math.sin(yaw / 2), w: Math.cos(yaw / 2) },
  };
}

function drawObject() {
  const t = objectTemplate();
  if (objectMesh) {
    objectGroup.remove(objectMesh);
    objectMesh.geometry.dispose();
  }
  const ok = (v) => Number.isFinite(v) && v > 0;
  let geom;
  if (t.type === 'cylinder') {
    geom = new THREE.CylinderGeometry(ok(t.radius) ? t.radius : 0.01, ok(t.radius) ? t.radius : 0.01, ok(t.height) ? t.height : 0.01, 32);
    geom.rotateX(Math.PI / 2); // three's cylinders run along y; ours along the object's z
  } else {
    geom = new THREE.BoxGeometry(ok(t.size_x) ? t.size_x : 0.01, ok(t.size_y) ? t.size_y : 0.01, ok(t.size_z) ? t.size_z : 0.01);
  }
  objectMesh = new THREE.Mesh(geom, objectMaterial);
  objectGroup.add(objectMesh);
  requestRender();
  const pose = objectPose();
  objectGroup.position.set(pose.position.x, pose.position.y, pose.position.z);
  objectGroup.quaternion.set(pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w);
  $('obj-dims-cylinder').classList.toggle('hidden', t.type !== 'cylinder');
  $('obj-dims-box').classList.toggle('hidden', t.type !== 'box');
}

// ------------------------------------------------------------------------------------------ grasps

let graspLines = null;

function gripperGlyph(width, depth) {
  // A parallel-jaw gripper in the TCP frame: fingers along +z ending at the TCP, opening along y.
  const w = width / 2;
  const d = depth;
  const s = 0.05; // stem length [m]
  return [
    [0, -w, -d], [0, w, -d],
    [0, -w, -d], [0, -w, 0],
    [0, w, -d], [0, w, 0],
    [0, 0, -d], [0, 0, -d - s],
  ];
}

function drawGrasps(grasps) {
  if (graspLines) {
    scene.remove(graspLines);
    graspLines.geometry.dispose();
    graspLines = null;
  }
  state.graspGlyphs = 0;
  requestRender();
  if (!grasps.length) return;
  const glyph = gripperGlyph(robotInfo.gripper.max_opening, Math.max(robotInfo.gripper.finger_depth, 0.03));
  const pos = new Float32Array(grasps.length * glyph.length * 3);
  const col = new Float32Array(pos.length);
  const v = new THREE.Vector3();
  grasps.forEach((g, k) => {
    const T = poseToMatrix(g.pose);
    const [r, gg, b] = viridis(g.probability);
    glyph.forEach((p, j) => {
      v.set(p[0], p[1], p[2]).applyMatrix4(T);
      const o = 3 * (k * glyph.length + j);
      pos.set([v.x, v.y, v.z], o);
      col.set([r, gg, b], o);
    });
  });
  const geom = new THREE.BufferGeometry();
  geom.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geom.setAttribute('color', new THREE.BufferAttribute(col, 3));
  graspLines = new THREE.LineSegments(geom, new THREE.LineBasicMaterial({ vertexColors: true }));
  scene.add(graspLines);
  state.graspGlyphs = grasps.length;
}

async function sampleGrasps() {
  clearProblem();
  drawObject();
  $('grasp-status').textContent = 'sampling…';
  try {
    const r = await busy(() =>
      api('POST', `/v1/robots/${state.robot}/grasps`, {
        object_pose: objectPose(),
        object: objectTemplate(),
        n: Number($('grasp-n').value),
        sampler: $('sampler').value,
        seed: 1,
      }),
    );
    drawGrasps(r.grasps);
    orbit.target.copy(objectGroup.position); // look at what was asked about
    orbit.update();
    const best = r.grasps.length ? r.grasps[0].probability.toFixed(3) : '-';
    const reachable = r.grasps.filter((g) => g.probability > 0.5).length;
    $('grasp-status').textContent = `${r.grasps.length} grasps (${r.sampler}), ${reachable} with P > 0.5, best P = ${best}`;
  } catch (err) {
    drawGrasps([]);
    $('grasp-status').textContent = 'failed';
    showProblem(err, '/grasps');
  }
}

// ------------------------------------------------------------------------------------------ scene

const obstacleGroup = new THREE.Group();
scene.add(obstacleGroup);

async function loadSceneFile(file) {
  clearProblem();
  const text = await file.text();
  obstacleGroup.clear();
  state.obstaclesDrawn = 0;
  try {
    state.obstacles = parseSceneText(text, file.name, robotInfo ? [robotInfo.base_frame] : []);
  } catch (err) {
    state.obstacles = [];
    $('scene-status').textContent = `${file.name}: not loaded`;
    showProblem(err, `scene ${file.name}`);
    return;
  }
  for (const o of state.obstacles) {
    const obj = obstacleObject(o);
    if (obj) obstacleGroup.add(obj);
  }
  state.obstaclesDrawn = obstacleGroup.children.length;
  $('scene-status').textContent = `${file.name}: ${state.obstacles.length} obstacles`;
  requestRender();
}

// ------------------------------------------------------------------------------------------ plans

let trajectory = null;
let playStart = 0;

function stopTrajectory() {
  state.trajectoryPlaying = false;
}

function playTrajectory() {
  if (!trajectory) return;
  playStart = performance.now();
  state.trajectoryPlaying = true;
  state.trajectoryFramesDrawn = 0;
  requestRender();
}

function stepTrajectory(now) {
  if (!state.trajectoryPlaying || !trajectory) return;
  const pts = trajectory.points;
  const t = (now - playStart) / 1000;
  const end = pts[pts.length - 1].time_from_start;
  let k = 0;
  while (k < pts.length - 2 && pts[k + 1].time_from_start < t) k += 1;
  const a = pts[k];
  const b = pts[Math.min(k + 1, pts.length - 1)];
  const span = Math.max(b.time_from_start - a.time_from_start, 1e-9);
  const u = Math.min(Math.max((t - a.time_from_start) / span, 0), 1);
  const q = a.positions.map((x, i) => x + u * (b.positions[i] - x));
  setConfiguration(q, { sliders: t >= end });
  state.trajectoryFramesDrawn += 1;
  if (t >= end) state.trajectoryPlaying = false;
}

function planSummary(r, what) {
  const s = r.statistics || {};
  const time = s.total_time ?? s.planning_time;
  if (r.success) {
    const n = r.trajectory.points.length;
    const dur = r.trajectory.points[n - 1].time_from_start;
    return `${what}: success, ${n} points, ${dur.toFixed(2)} s of motion${time != null ? `, found in ${(1000 * time).toFixed(0)} ms` : ''}`;
  }
  return `${what}: no plan (${r.reason})${r.message ? `: ${r.message}` : ''}`;
}

async function runPlanner(kind) {
  clearProblem();
  drawObject();
  stopTrajectory();
  $('plan-status').textContent = `running ${kind}…`;
  const start = robotInfo.joints.map((j) => j.home);
  const options = { time_budget: Number($('budget').value) };
  const body =
    kind === 'plan'
      ? { start, object_pose: objectPose(), object: objectTemplate(), obstacles: state.obstacles, options, seed: 1 }
      : { start, goal: { type: 'joints', positions: jointValues() }, obstacles: state.obstacles, options, seed: 1 };
  try {
    const r = await busy(() => api('POST', `/v1/robots/${state.robot}/${kind}`, body));
    state.lastPlan = { kind, success: r.success, reason: r.reason ?? null };
    $('plan-status').textContent = planSummary(r, `/${kind}`);
    if (r.success) {
      trajectory = r.trajectory;
      state.trajectoryPoints = trajectory.points.length;
      $('play').disabled = false;
      playTrajectory();
    } else {
      showProblem(new ProblemError(200, { title: r.reason, detail: r.message || planSummary(r, `/${kind}`) }), `/${kind}`);
    }
  } catch (err) {
    state.lastPlan = { kind, success: false, reason: null };
    $('plan-status').textContent = `/${kind}: refused`;
    showProblem(err, `/${kind}`);
  }
}

// ------------------------------------------------------------------------------------------ wiring

function animate(now) {
  frameRequested = false;
  stepTrajectory(now);
  renderer.render(scene, camera);
  state.framesRendered += 1;
  if (state.trajectoryPlaying) requestRender();
}

async function main() {
  const params = new URLSearchParams(window.location.search);
  // The collision meshes (STL, ~0.1 MB for the panda) by default: the visual ones (COLLADA, ~10 MB)
  // take seconds to parse, and the page should show the robot at once.
  if (params.get('meshes') === 'visual') $('visual-meshes').checked = true;
  drawObject();
  let list;
  try {
    list = await prefetched('/v1/robots');
  } catch (err) {
    $('robot-status').textContent = 'could not list robots';
    document.body.dataset.state = 'error';
    showProblem(err, '/v1/robots');
    return;
  }
  const sel = $('robot');
  for (const r of list.robots) sel.append(new Option(r.name, r.name));
  const wanted = params.get('robot');
  if (wanted && list.robots.some((r) => r.name === wanted)) sel.value = wanted;
  const reload = async () => {
    clearProblem();
    drawGrasps([]);
    try {
      await loadRobot(sel.value);
    } catch (err) {
      $('robot-status').textContent = 'robot failed to load';
      document.body.dataset.state = 'error';
      showProblem(err, `robot ${sel.value}`);
      return;
    }
    await loadVoxels();
  };
  sel.addEventListener('change', reload);
  $('visual-meshes').addEventListener('change', reload);
  $('home').addEventListener('click', () => setConfiguration(robotInfo.joints.map((j) => j.home)));
  for (const id of ['heat-mode', 'slice-axis', 'slice', 'slice-layer']) {
    $(id).addEventListener('input', () => drawHeat().catch((err) => showProblem(err, '/reachability')));
  }
  for (const id of ['obj-type', 'obj-radius', 'obj-height', 'obj-sx', 'obj-sy', 'obj-sz', 'obj-x', 'obj-y', 'obj-z', 'obj-yaw']) {
    $(id).addEventListener('input', drawObject);
  }
  $('grasps').addEventListener('click', sampleGrasps);
  $('plan').addEventListener('click', () => runPlanner('plan'));
  $('motion').addEventListener('click', () => runPlanner('motion'));
  $('play').addEventListener('click', playTrajectory);
  const drop = $('drop');
  drop.addEventListener('dragover', (e) => {
    e.preventDefault();
    drop.classList.add('over');
  });
  drop.addEventListener('dragleave', () => drop.classList.remove('over'));
  drop.addEventListener('drop', (e) => {
    e.preventDefault();
    drop.classList.remove('over');
    if (e.dataTransfer.files.length) loadSceneFile(e.dataTransfer.files[0]);
  });
  $('scene-file').addEventListener('change', (e) => {
    if (e.target.files.length) loadSceneFile(e.target.files[0]);
  });
  await reload();
}

main();
