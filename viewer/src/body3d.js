// The MuJoCo biped in 3-D (three.js), from the body poses in its trace: one group per body,
// its solids in the body frame as MuJoCo defines them (z up; capsules and cylinders along z).
import * as THREE from 'three';
import { sampleAt } from './data.js';

function solid(shape) {
  const [a, b, c] = shape.size;
  switch (shape.type) {
    case 'box': return new THREE.BoxGeometry(2 * a, 2 * b, 2 * c);
    case 'sphere': return new THREE.SphereGeometry(a, 16, 12);
    case 'ellipsoid': return new THREE.SphereGeometry(1, 16, 12).scale(a, b, c);
    case 'capsule': return new THREE.CapsuleGeometry(a, 2 * b, 4, 12).rotateX(Math.PI / 2);
    case 'cylinder': return new THREE.CylinderGeometry(a, a, 2 * b, 16).rotateX(Math.PI / 2);
    default: return null;
  }
}

function obstacleMesh(o, material) {
  const height = 1.0;  // m, as in the MuJoCo frames
  let shape;
  if (o.type === 'polygon') {
    shape = new THREE.Shape(o.vertices.map(([x, y]) => new THREE.Vector2(x, y)));
  } else {
    shape = new THREE.Shape();
    const [rx, ry] = o.type === 'circle' ? [o.radius, o.radius] : o.radii;
    shape.absellipse(0, 0, rx, ry, 0, 2 * Math.PI, false, o.type === 'ellipse' ? o.angle : 0);
  }
  const mesh = new THREE.Mesh(new THREE.ExtrudeGeometry(shape, { depth: height, bevelEnabled: false }), material);
  if (o.type !== 'polygon') mesh.position.set(o.center[0], o.center[1], 0);
  return mesh;
}

export class BodyView {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 200);
    this.camera.up.set(0, 0, 1);
  }

  setEpisode(scenario, episode, goalTolerance) {
    const body = episode.body;
    this.body = body;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf2f5f8);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, -4, 8);
    this.scene.add(sun);
    // A floor with a 1 m grid around the scenario (GridHelper lies in x-z: turned into x-y).
    const points = [scenario.start, scenario.goal, ...episode.path.x.map((x, i) => [x, episode.path.y[i]])];
    const xs = points.map((p) => p[0]), ys = points.map((p) => p[1]);
    const cx = Math.round((Math.min(...xs) + Math.max(...xs)) / 2), cy = Math.round((Math.min(...ys) + Math.max(...ys)) / 2);
    const size = 2 * Math.ceil(Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)) / 2 + 6);
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(size, size),
      new THREE.MeshStandardMaterial({ color: 0xd9dde2, roughness: 1 }));
    floor.position.set(cx, cy, -0.002);
    this.scene.add(floor);
    const grid = new THREE.GridHelper(size, size, 0x9aa0a8, 0xb3b8bf);
    grid.rotateX(Math.PI / 2);
    grid.position.set(cx, cy, 0);
    this.scene.add(grid);
    const obstacle = new THREE.MeshStandardMaterial({ color: 0x8a8f99, transparent: true, opacity: 0.85 });
    for (const o of scenario.obstacles) this.scene.add(obstacleMesh(o, obstacle));
    const goal = new THREE.Mesh(new THREE.CircleGeometry(goalTolerance, 32),
      new THREE.MeshBasicMaterial({ color: 0x28a046, transparent: true, opacity: 0.5 }));
    goal.position.set(scenario.goal[0], scenario.goal[1], 0.003);
    this.scene.add(goal);
    this.groups = body.bodies.map(() => new THREE.Group());
    for (const group of this.groups) this.scene.add(group);
    for (const shape of body.shapes) {
      const geometry = solid(shape);
      if (!geometry) continue;
      const [r, g, b, alpha] = shape.rgba;
      const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({
        color: new THREE.Color(r, g, b), transparent: alpha < 1, opacity: alpha, roughness: 0.7 }));
      const [x, y, z] = shape.position, [qw, qx, qy, qz] = shape.quaternion;
      mesh.position.set(x, y, z);
      mesh.quaternion.set(qx, qy, qz, qw);
      this.groups[shape.body].add(mesh);
    }
    this.resize();
  }

  resize() {
    const width = this.canvas.clientWidth || 400, height = this.canvas.clientHeight || 300;
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
  }

  // Poses of the sample at or before t; the camera follows the first body (the torso).
  draw(t) {
    if (!this.body) return;
    const b = this.body, n = b.bodies.length;
    const i = sampleAt(b.t, t), base = i * n * 7;
    for (let k = 0; k < n; ++k) {
      const o = base + 7 * k, q = b.poses;
      this.groups[k].position.set(q[o], q[o + 1], q[o + 2]);
      this.groups[k].quaternion.set(q[o + 4], q[o + 5], q[o + 6], q[o + 3]);
    }
    const torso = this.groups[0].position;
    this.camera.position.set(torso.x - 2.2, torso.y - 2.6, 1.9);
    this.camera.lookAt(torso.x, torso.y, 0.6);
    this.renderer.render(this.scene, this.camera);
  }
}

// The page's main script finds the view here (this script comes first in pages with MuJoCo episodes).
window.carrotBodyView = BodyView;
