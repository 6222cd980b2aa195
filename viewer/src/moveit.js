// MoveIt PlanningScene messages (parsed from YAML or JSON) as the service's wire obstacles, in the
// page. The conventions are those of the Python reader, service/gmmgrasp/collision/moveit.py, kept
// the same rule for rule (tests/unit/viewer/test_scene_moveit.py compares the two on one scene):
//   - only world.collision_objects[] matter; each has an id, an optional object pose (MoveIt >= 1.1:
//     the primitive and mesh poses are relative to it) and primitives/primitive_poses and
//     meshes/mesh_poses, paired one to one;
//   - a box's dimensions are its full edges [x, y, z], a cylinder's [height, radius] (centred, axis
//     along its local z), a sphere's [radius]; primitive types are 1 box, 2 sphere, 3 cylinder (or
//     their names); cones, planes and operations other than ADD are refused with the object's id;
//   - positions and quaternions (x, y, z, w) are lists or {x, y, z[, w]} maps;
//   - every object is in the robot's base frame: header.frame_id empty, "world", "/world" or one of
//     baseFrames (the page has no transforms of other frames, so any other frame is refused);
//   - each primitive or mesh is one obstacle named <id>, or <id>/<k> when the object has more.
// Sizes are not checked here: the service validates the obstacles when a /plan or /motion sends them.

export class PlanningSceneError extends Error {}

const PRIMITIVE_TYPES = { 1: 'box', 2: 'sphere', 3: 'cylinder', 4: 'cone' };
const IDENTITY_FRAMES = new Set(['', 'world', '/world']);
const DIMENSIONS = { box: 3, sphere: 1, cylinder: 2 };

const isMapping = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
const show = (v) => JSON.stringify(v) ?? String(v);

function vector(value, keys, where) {
  let v = value;
  if (isMapping(v)) {
    const missing = [...keys].find((k) => !(k in v));
    if (missing !== undefined) throw new PlanningSceneError(`${where}: missing '${missing}'`);
    v = [...keys].map((k) => v[k]);
  }
  const flat = Array.isArray(v) ? v.flat(Infinity) : [v];
  if (flat.length !== keys.length || !flat.every((x) => typeof x === 'number' && Number.isFinite(x))) {
    throw new PlanningSceneError(`${where}: expected ${keys.length} finite numbers, got ${show(value)}`);
  }
  return flat;
}

// A rigid transform as { p: [x, y, z], q: [x, y, z, w] } (q unit).
const IDENTITY = { p: [0, 0, 0], q: [0, 0, 0, 1] };

function quatMultiply([ax, ay, az, aw], [bx, by, bz, bw]) {
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

function rotate(q, v) {
  const [x, y, z] = quatMultiply(quatMultiply(q, [...v, 0]), [-q[0], -q[1], -q[2], q[3]]);
  return [x, y, z];
}

// T_a_c = T_a_b * T_b_c
function compose(T_a_b, T_b_c) {
  const r = rotate(T_a_b.q, T_b_c.p);
  return { p: [0, 1, 2].map((i) => T_a_b.p[i] + r[i]), q: quatMultiply(T_a_b.q, T_b_c.q) };
}

// geometry_msgs/Pose -> transform (a missing pose, position or orientation is the identity's)
function pose(value, where) {
  if (value === undefined || value === null) return IDENTITY;
  if (!isMapping(value)) throw new PlanningSceneError(`${where}: expected a pose with position and orientation`);
  const p = value.position == null ? [0, 0, 0] : vector(value.position, 'xyz', `${where}/position`);
  let q = [0, 0, 0, 1];
  if (value.orientation != null) {
    q = vector(value.orientation, 'xyzw', `${where}/orientation`);
    const norm = Math.hypot(...q);
    if (norm < 1e-9) throw new PlanningSceneError(`${where}/orientation: zero quaternion`);
    q = q.map((c) => c / norm);
  }
  return { p, q };
}

// The wire pose, quaternion (x, y, z, w) with w >= 0 (as the service writes them)
function wirePose({ p, q }) {
  const norm = Math.hypot(...q);
  const s = (q[3] < 0 ? -1 : 1) / norm;
  return {
    position: { x: p[0], y: p[1], z: p[2] },
    orientation: { x: q[0] * s, y: q[1] * s, z: q[2] * s, w: q[3] * s },
  };
}

function primitive(prim, T, name, where) {
  if (!isMapping(prim)) throw new PlanningSceneError(`${where}: expected a SolidPrimitive`);
  const kind = Number.isInteger(prim.type) ? PRIMITIVE_TYPES[prim.type] ?? prim.type : String(prim.type).toLowerCase();
  const dims = [prim.dimensions ?? []].flat(Infinity);
  if (!(kind in DIMENSIONS)) {
    throw new PlanningSceneError(`${where}: primitive type ${show(kind)} is not supported (box, sphere, cylinder)`);
  }
  if (dims.length < DIMENSIONS[kind]) {
    throw new PlanningSceneError(`${where}: a ${kind} needs ${DIMENSIONS[kind]} dimensions, got ${show(dims)}`);
  }
  if (!dims.every((d) => typeof d === 'number' && Number.isFinite(d))) {
    throw new PlanningSceneError(`${where}: dimensions must be finite numbers, got ${show(dims)}`);
  }
  const wire = { type: kind, name, pose: wirePose(T) };
  if (kind === 'box') return { ...wire, size: { x: dims[0], y: dims[1], z: dims[2] } };
  if (kind === 'sphere') return { ...wire, radius: dims[0] };
  return { ...wire, radius: dims[1], length: dims[0] };
}

function mesh(value, T, name, where) {
  if (!isMapping(value)) throw new PlanningSceneError(`${where}: expected a shape_msgs/Mesh`);
  const vertices = (value.vertices || []).map((v, i) => {
    const [x, y, z] = vector(v, 'xyz', `${where}/vertices/${i}`);
    return { x, y, z };
  });
  const triangles = (value.triangles || []).map((tri, i) => {
    const idx = vector(isMapping(tri) ? tri.vertex_indices : tri, 'abc', `${where}/triangles/${i}`);
    if (!idx.every((k) => Number.isInteger(k) && k >= 0 && k < Math.max(vertices.length, 1))) {
      throw new PlanningSceneError(`${where}/triangles: indices must be integers in [0, ${vertices.length})`);
    }
    return { vertex_indices: idx };
  });
  return { type: 'mesh', name, pose: wirePose(T), vertices, triangles };
}

function paired(obj, shapesKey, posesKey, where) {
  const shapes = obj[shapesKey] || [];
  const poses = obj[posesKey] || [];
  if (poses.length !== shapes.length) {
    throw new PlanningSceneError(`${where}: ${shapes.length} ${shapesKey} but ${poses.length} ${posesKey}`);
  }
  return shapes.map((s, i) => [s, poses[i]]);
}

// The world's collision objects of a parsed PlanningScene as wire obstacles in the base frame.
export function planningSceneObstacles(scene, baseFrames = []) {
  const world = scene.world || {};
  const objects = isMapping(world) ? world.collision_objects || [] : null;
  if (!Array.isArray(objects)) throw new PlanningSceneError('planning scene: world.collision_objects must be a list');
  const out = [];
  objects.forEach((obj, i) => {
    const where = `world/collision_objects/${i}`;
    if (!isMapping(obj)) throw new PlanningSceneError(`${where}: expected a CollisionObject`);
    const oid = String(obj.id || `object${i}`);
    const op = 'operation' in obj ? obj.operation : 0;
    if (!(op === 0 || op === 'ADD' || op === null)) {
      // REMOVE / APPEND / MOVE are diffs, not scenes
      throw new PlanningSceneError(`${where} (${oid}): operation ${show(op)} is not ADD`);
    }
    const frame = String((obj.header || {}).frame_id || '');
    if (!IDENTITY_FRAMES.has(frame) && !baseFrames.includes(frame)) {
      const base = baseFrames.length ? `${baseFrames.join(', ')}, ` : '';
      throw new PlanningSceneError(
        `${where} (${oid}): frame '${frame}' is not the base frame (${base}world or empty); the page has no transform for it`,
      );
    }
    const T_base_obj = pose(obj.pose, `${where}/pose`);
    const shapes = [
      ...paired(obj, 'primitives', 'primitive_poses', where).map(([s, p]) => ['primitives', s, p]),
      ...paired(obj, 'meshes', 'mesh_poses', where).map(([s, p]) => ['meshes', s, p]),
    ];
    if (Array.isArray(obj.planes) ? obj.planes.length : obj.planes) {
      throw new PlanningSceneError(`${where} (${oid}): planes are not supported`);
    }
    shapes.forEach(([kind, shape, shapePose], k) => {
      const name = shapes.length === 1 ? oid : `${oid}/${k}`;
      const T = compose(T_base_obj, pose(shapePose, `${where}/${kind}/${k}/pose`));
      const build = kind === 'primitives' ? primitive : mesh;
      out.push(build(shape, T, name, `${where}/${kind}/${k}`));
    });
  });
  return out;
}
