// Top-down map on a 2-D canvas: obstacles, start and goal, each shown method's CoM path and
// footsteps up to the current time, and for the focused episode the robot, its subgoal, the
// LMPC's planned footsteps and the CBF half-planes of the current solve.
import { sampleAt } from './data.js';

const FOOT = { length: 0.22, width: 0.1 };  // drawn sole, m

function obstacleBounds(obstacle, grow) {
  if (obstacle.type === 'polygon') {
    for (const [x, y] of obstacle.vertices) grow(x, y);
  } else {
    const r = obstacle.type === 'circle' ? obstacle.radius : Math.max(...obstacle.radii);
    grow(obstacle.center[0] - r, obstacle.center[1] - r);
    grow(obstacle.center[0] + r, obstacle.center[1] + r);
  }
}

export function worldBounds(scenario, episodes) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  const grow = (x, y) => { x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y); };
  grow(...scenario.start);
  grow(...scenario.goal);
  for (const o of scenario.obstacles) obstacleBounds(o, grow);
  for (const e of episodes) for (let i = 0; i < e.path.x.length; i += 4) grow(e.path.x[i], e.path.y[i]);
  const margin = 0.08 * Math.max(x1 - x0, y1 - y0) + 0.5;
  return { x0: x0 - margin, y0: y0 - margin, x1: x1 + margin, y1: y1 + margin };
}

export class MapView {
  constructor(canvas) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.background = document.createElement('canvas');
  }

  // The static part (obstacles, start, goal, whole paths faintly) is drawn once per layout.
  // `width` x `height`: the canvas's CSS size, measured by the caller (one layout for all maps).
  setScene(scenario, shown, bounds, index, width, height) {
    this.scenario = scenario;
    this.shown = shown;  // [{episode, color, name}]
    this.index = index;
    const ratio = window.devicePixelRatio || 1;
    for (const c of [this.canvas, this.background]) { c.width = width * ratio; c.height = height * ratio; }
    const scale = Math.min(width / (bounds.x1 - bounds.x0), height / (bounds.y1 - bounds.y0)) * ratio;
    const cx = (bounds.x0 + bounds.x1) / 2, cy = (bounds.y0 + bounds.y1) / 2;
    this.transform = [scale, 0, 0, -scale, this.canvas.width / 2 - scale * cx, this.canvas.height / 2 + scale * cy];
    this.pixel = 1 / scale;
    const g = this.background.getContext('2d');
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.fillStyle = '#fbfbf8';
    g.fillRect(0, 0, this.background.width, this.background.height);
    g.setTransform(...this.transform);
    this.drawGridLines(g, bounds);
    g.fillStyle = '#8a8f99';
    g.strokeStyle = '#5d626b';
    g.lineWidth = 1.5 * this.pixel;
    for (const o of scenario.obstacles) { this.obstaclePath(g, o); g.fill(); g.stroke(); }
    g.fillStyle = 'rgba(40, 160, 70, 0.35)';
    g.beginPath(); g.arc(scenario.goal[0], scenario.goal[1], index.goal_tolerance, 0, 2 * Math.PI); g.fill();
    g.strokeStyle = '#1f7a38'; g.stroke();
    g.fillStyle = '#333';
    g.beginPath(); g.arc(scenario.start[0], scenario.start[1], 0.08, 0, 2 * Math.PI); g.fill();
    g.lineWidth = 2 * this.pixel;
    for (const { episode, color } of shown) {
      g.strokeStyle = color; g.globalAlpha = 0.25;
      this.polyline(g, episode.path.x, episode.path.y, episode.path.x.length);
      g.globalAlpha = 1;
    }
  }

  drawGridLines(g, b) {
    g.strokeStyle = '#e6e6e0';
    g.lineWidth = this.pixel;
    g.beginPath();
    for (let x = Math.ceil(b.x0); x <= b.x1; ++x) { g.moveTo(x, b.y0); g.lineTo(x, b.y1); }
    for (let y = Math.ceil(b.y0); y <= b.y1; ++y) { g.moveTo(b.x0, y); g.lineTo(b.x1, y); }
    g.stroke();
  }

  obstaclePath(g, o) {
    g.beginPath();
    if (o.type === 'circle') g.arc(o.center[0], o.center[1], o.radius, 0, 2 * Math.PI);
    else if (o.type === 'ellipse') g.ellipse(o.center[0], o.center[1], o.radii[0], o.radii[1], o.angle, 0, 2 * Math.PI);
    else { o.vertices.forEach(([x, y], i) => (i ? g.lineTo(x, y) : g.moveTo(x, y))); g.closePath(); }
  }

  polyline(g, xs, ys, count) {
    if (count < 2) return;
    g.beginPath();
    g.moveTo(xs[0], ys[0]);
    for (let i = 1; i < count; ++i) g.lineTo(xs[i], ys[i]);
    g.stroke();
  }

  foot(g, x, y, heading) {
    g.save();
    g.translate(x, y);
    g.rotate(heading);
    g.fillRect(-FOOT.length / 2, -FOOT.width / 2, FOOT.length, FOOT.width);
    g.restore();
  }

  arrow(g, x0, y0, x1, y1, head) {
    const a = Math.atan2(y1 - y0, x1 - x0);
    g.beginPath(); g.moveTo(x0, y0); g.lineTo(x1, y1); g.stroke();
    g.beginPath();
    g.moveTo(x1, y1);
    g.lineTo(x1 - head * Math.cos(a - 0.4), y1 - head * Math.sin(a - 0.4));
    g.lineTo(x1 - head * Math.cos(a + 0.4), y1 - head * Math.sin(a + 0.4));
    g.closePath(); g.fill();
  }

  // Draws the state at time t; `focus` is the episode whose details (robot, subgoal, plan,
  // half-planes, grid footprint) are drawn. Returns what was drawn for the readouts.
  draw(t, focus) {
    const g = this.context;
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.drawImage(this.background, 0, 0);
    g.setTransform(...this.transform);
    const px = this.pixel;
    for (const { episode, color } of this.shown) {
      const p = episode.path, s = episode.step;
      const i = sampleAt(p.t, t), k = sampleAt(s.t, t);
      g.strokeStyle = color; g.lineWidth = 2.5 * px;
      this.polyline(g, p.x, p.y, i + 1);
      for (let j = 0; j <= k; ++j) {  // the stance foot of every step begun so far
        g.fillStyle = s.right[j] ? color : shade(color);
        this.foot(g, s.stance_foot_x[j], s.stance_foot_y[j], s.heading[j]);
      }
      g.fillStyle = color;
      g.beginPath(); g.arc(p.x[i], p.y[i], 0.07, 0, 2 * Math.PI); g.fill();
    }
    if (!focus) return;
    const e = focus.episode, p = e.path, s = e.step, v = e.solve;
    const i = sampleAt(p.t, t), k = sampleAt(s.t, t), j = v.t.length ? sampleAt(v.t, t) : -1;
    const x = p.x[i], y = p.y[i], h = p.heading[i];
    // CBF half-planes of the current solve: the forbidden side of each line is shaded.
    if (j >= 0) {
      for (const [bx, by, nx, ny, clearance] of v.half_planes[j] || []) {
        const ox = bx + nx * clearance, oy = by + ny * clearance, tx = -ny, ty = nx, L = 2.5, d = 0.25;
        g.fillStyle = 'rgba(220, 60, 60, 0.13)';
        g.beginPath();
        g.moveTo(ox + tx * L, oy + ty * L); g.lineTo(ox - tx * L, oy - ty * L);
        g.lineTo(ox - tx * L - nx * d, oy - ty * L - ny * d); g.lineTo(ox + tx * L - nx * d, oy + ty * L - ny * d);
        g.closePath(); g.fill();
        g.strokeStyle = 'rgba(200, 40, 40, 0.8)'; g.lineWidth = 1.5 * px;
        g.beginPath(); g.moveTo(ox + tx * L, oy + ty * L); g.lineTo(ox - tx * L, oy - ty * L); g.stroke();
      }
    }
    // The occupancy grid's footprint (docs/viewer.md), dashed.
    const grid = this.index.grid;
    g.save();
    g.translate(x, y); g.rotate(h);
    g.setLineDash([6 * px, 4 * px]); g.strokeStyle = 'rgba(60, 60, 60, 0.5)'; g.lineWidth = px;
    g.strokeRect(-grid.behind, -grid.side, grid.ahead + grid.behind, 2 * grid.side);
    g.restore();
    // The robot: its radius, heading, stance foot.
    g.strokeStyle = focus.color; g.lineWidth = 1.5 * px;
    g.beginPath(); g.arc(x, y, this.index.robot_radius, 0, 2 * Math.PI); g.stroke();
    g.fillStyle = focus.color;
    this.arrow(g, x, y, x + 0.45 * Math.cos(h), y + 0.45 * Math.sin(h), 0.12);
    g.strokeStyle = '#111'; g.lineWidth = 2 * px;
    g.save(); g.translate(s.stance_foot_x[k], s.stance_foot_y[k]); g.rotate(s.heading[k]);
    g.strokeRect(-FOOT.length / 2, -FOOT.width / 2, FOOT.length, FOOT.width);
    g.restore();
    // The LMPC's plan over its horizon at this solve.
    if (j >= 0) {
      g.strokeStyle = '#e07b00'; g.lineWidth = 2 * px;
      for (const [fx, fy] of v.footsteps[j] || []) {
        g.save(); g.translate(fx, fy); g.rotate(s.heading[k]);
        g.strokeRect(-FOOT.length / 2, -FOOT.width / 2, FOOT.length, FOOT.width);
        g.restore();
      }
    }
    // The subgoal (d_c, phi_c) of this step, from the CoM at the step's start.
    g.strokeStyle = '#7b2cbf'; g.fillStyle = '#7b2cbf'; g.lineWidth = 2.5 * px;
    this.arrow(g, s.com_x[k], s.com_y[k], s.target_x[k], s.target_y[k], 0.15);
  }
}

function shade(color) {
  return color.replace('rgb(', 'rgba(').replace(')', ', 0.45)');
}
