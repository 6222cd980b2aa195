// Scene files dropped on the page: a JSON list of obstacles in the service's wire format (or an object
// with an "obstacles" list, as in a /plan body). The service validates them when they are sent with a
// /plan or /motion; here they are only parsed and drawn.
import * as THREE from 'three';

export class SceneFileError extends Error {
  constructor(detail) {
    super(detail);
    this.problem = { title: 'Scene file not read', detail };
  }
}

export function parseSceneText(text, name) {
  let data;
  try {
    data = JSON.parse(text);
  } catch (err) {
    throw new SceneFileError(`${name} is not JSON: ${err.message}`);
  }
  const obstacles = Array.isArray(data) ? data : data && data.obstacles;
  if (!Array.isArray(obstacles)) {
    throw new SceneFileError(`${name}: expected a list of obstacles or an object with an "obstacles" list`);
  }
  return obstacles;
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
