// Scene files dropped on the page: a JSON list of obstacles in the service's wire format (or an object
// with an "obstacles" list, as in a /plan body), or a MoveIt PlanningScene (YAML, as MoveIt and
// MotionBenchMaker write it, or JSON), whose collision objects become wire obstacles (moveit.js). The
// service validates the obstacles when they are sent with a /plan or /motion; here they are only
// parsed and drawn.
import * as THREE from 'three';
import { load as loadYaml } from 'js-yaml';
import { PlanningSceneError, planningSceneObstacles } from './moveit.js';

export class SceneFileError extends Error {
  constructor(detail) {
    super(detail);
    this.problem = { title: 'Scene file not read', detail };
  }
}

const isYamlName = (name) => /\.ya?ml$/i.test(name);

function parseText(text, name) {
  if (isYamlName(name)) {
    try {
      return loadYaml(text, { filename: name });
    } catch (err) {
      throw new SceneFileError(`${name} is not YAML: ${err.message}`);
    }
  }
  try {
    return JSON.parse(text);
  } catch (err) {
    if (/\.json$/i.test(name)) throw new SceneFileError(`${name} is not JSON: ${err.message}`);
    try {
      return loadYaml(text, { filename: name }); // any other name: JSON, else YAML (JSON is YAML too)
    } catch (yamlErr) {
      throw new SceneFileError(`${name} is neither JSON (${err.message}) nor YAML: ${yamlErr.message}`);
    }
  }
}

// The wire obstacles of a scene file's text; ``baseFrames``: the frames a PlanningScene's objects may
// name as their header.frame_id besides "world" and "" (the robot's base frame).
export function parseSceneText(text, name, baseFrames = []) {
  const data = parseText(text, name);
  if (Array.isArray(data)) return data;
  const mapping = data !== null && typeof data === 'object';
  if (mapping && Array.isArray(data.obstacles)) return data.obstacles;
  // a PlanningScene: any other mapping of a YAML file (as the Python reader takes it), a JSON one with a world
  if (mapping && !('obstacles' in data) && ('world' in data || isYamlName(name))) {
    try {
      return planningSceneObstacles(data, baseFrames);
    } catch (err) {
      if (err instanceof PlanningSceneError) throw new SceneFileError(`${name}: ${err.message}`);
      throw err;
    }
  }
  throw new SceneFileError(
    `${name}: expected a list of obstacles, an object with an "obstacles" list, or a MoveIt PlanningScene`,
  );
}

const material = new THREE.MeshPhongMaterial({ color: 0x7f8ea3, transparent: true, opacity: 0.6 });

const num = (v, fallback) => (Number.isFinite(v) && v > 0 ? v : fallback);

// A three.js object for one wire obstacle (null when it cannot be drawn; the service will say why).
export function obstacleObject(o) {
  if (!o || typeof o !== 'object' || !o.pose || !o.pose.position || !o.pose.orientation) return null;
  let geom;
  if (o.type === 'box' && o.size) {
    geom = new THREE.BoxGeometry(num(o.size.x, 0.01), num(o.size.y, 0.01), num(o.size.z, 0.01));
  } else if (o.type === 'sphere') {
    geom = new THREE.SphereGeometry(num(o.radius, 0.01), 24, 16);
  } else if (o.type === 'cylinder') {
    geom = new THREE.CylinderGeometry(num(o.radius, 0.01), num(o.radius, 0.01), num(o.length, 0.01), 24);
    geom.rotateX(Math.PI / 2); // three's cylinders run along y, the service's along the pose's z
  } else if (o.type === 'mesh' && Array.isArray(o.vertices) && Array.isArray(o.triangles)) {
    geom = new THREE.BufferGeometry();
    geom.setAttribute('position', new THREE.Float32BufferAttribute(o.vertices.flatMap((v) => [v.x, v.y, v.z]), 3));
    geom.setIndex(o.triangles.flatMap((t) => t.vertex_indices));
    geom.computeVertexNormals();
  } else {
    return null;
  }
  const mesh = new THREE.Mesh(geom, material);
  const p = o.pose.position;
  const q = o.pose.orientation;
  mesh.position.set(p.x, p.y, p.z);
  mesh.quaternion.set(q.x, q.y, q.z, q.w).normalize();
  mesh.name = o.name || '';
  return mesh;
}
