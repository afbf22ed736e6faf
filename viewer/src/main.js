// carrot view: the page's controller. It reads the embedded data, builds the controls, and
// redraws the map, grid inset, plots and 3-D view whenever the timeline's time changes.
// window.carrotViewer is the page's small API (used by the browser test, handy in a console).
import uPlotCss from 'uplot/dist/uPlot.min.css';
import css from './style.css';
import { readIndex, decodeEpisode, gridCells, episodeDuration, sampleAt, ViewerDataError } from './data.js';
import { MapView, worldBounds } from './map.js';
import { Plots } from './plots.js';

const COLORS = ['rgb(31, 119, 180)', 'rgb(255, 127, 14)', 'rgb(44, 160, 44)', 'rgb(214, 39, 40)',
  'rgb(148, 103, 189)', 'rgb(140, 86, 75)', 'rgb(227, 119, 194)', 'rgb(23, 190, 207)'];
const SPEEDS = [0.25, 0.5, 1, 2, 4, 8];

const api = { ready: false, error: null, openMs: null };
window.carrotViewer = api;

function element(tag, attributes = {}, ...children) {
  const e = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key === 'class') e.className = value; else e.setAttribute(key, value);
  }
  for (const child of children) e.append(child);
  return e;
}

function showError(message) {
  api.error = message;
  const root = document.getElementById('carrot-viewer') || document.body;
  let box = document.getElementById('error');
  if (!box) {
    box = element('div', { id: 'error', class: 'error', role: 'alert' });
    root.prepend(box);
  }
  box.textContent = `carrot view: ${message}`;
  const loading = document.getElementById('loading');
  if (loading) loading.remove();
}

class Viewer {
  constructor(index, blobs) {
    this.index = index;
    this.blobs = blobs;
    this.decoded = new Map();  // blob number -> episode
    this.time = 0;
    this.playing = false;
    this.speed = 1;
    this.sideBySide = false;
    this.methods = [...new Set(index.scenarios.flatMap((s) => s.episodes.map((e) => e.method)))];
    this.colors = new Map(this.methods.map((m, i) => [m, COLORS[i % COLORS.length]]));
    this.hidden = new Set();
    this.build();
  }

  build() {
    const root = document.getElementById('carrot-viewer');
    root.textContent = '';
    const index = this.index;
    this.scenarioPicker = element('select', { id: 'scenario-picker', 'aria-label': 'scenario' });
    for (const s of index.scenarios) this.scenarioPicker.append(element('option', { value: s.key }, s.key));
    this.methodPicker = element('select', { id: 'method-picker', 'aria-label': 'focused method' });
    this.methodBoxes = element('span', { id: 'methods' });
    this.layout = element('label', {}, element('input', { type: 'checkbox', id: 'side-by-side' }), ' side by side');
    this.play = element('button', { id: 'play', type: 'button' }, 'Play');
    this.speedPicker = element('select', { id: 'speed', 'aria-label': 'speed' });
    for (const s of SPEEDS) this.speedPicker.append(element('option', { value: s }, `${s}x`));
    this.speedPicker.value = '1';
    this.scrubber = element('input', { id: 'scrubber', type: 'range', min: 0, max: 1, step: 0.01, value: 0 });
    this.readouts = {};
    const readout = (id, label) => {
      this.readouts[id] = element('span', { id: `readout-${id}`, class: 'value' });
      return element('div', { class: 'readout' }, element('span', { class: 'label' }, label), this.readouts[id]);
    };
    const warnings = element('div', { id: 'warnings' });
    if (index.broken && index.broken.length) {
      warnings.className = 'warning';
      warnings.append(`${index.broken.length} trajectory file(s) could not be read:`);
      const list = element('ul');
      for (const b of index.broken) list.append(element('li', {}, b));
      warnings.append(list);
    }
    this.mapArea = element('div', { id: 'maps', class: 'maps' });
    this.gridCanvas = element('canvas', { id: 'grid', width: 192, height: 192 });
    this.gridNote = element('div', { class: 'note', id: 'grid-note' });
    this.bodyCanvas = element('canvas', { id: 'body3d' });
    this.bodyPanel = element('div', { class: 'panel', id: 'body-panel' }, element('h3', {}, 'MuJoCo body'), this.bodyCanvas);
    this.plotArea = element('div', { id: 'plots' });
    root.append(
      element('header', {}, element('h1', {}, `carrot view: ${index.title}`),
        element('span', { class: 'version' }, `carrot ${index.carrot_version}`)),
      warnings,
      element('div', { class: 'controls' }, element('label', {}, 'Scenario ', this.scenarioPicker),
        element('label', {}, 'Focus ', this.methodPicker), this.methodBoxes, this.layout),
      element('div', { class: 'timeline' }, this.play, this.speedPicker, this.scrubber),
      element('div', { class: 'main' }, this.mapArea,
        element('div', { class: 'side' },
          element('div', { class: 'panel readouts' }, readout('time', 'time'), readout('step', 'step'),
            readout('position', 'CoM'), readout('heading', 'heading'), readout('subgoal', 'subgoal'),
            readout('mpc', 'MPC'), readout('outcome', 'outcome')),
          element('div', { class: 'panel' }, element('h3', {}, 'Occupancy grid the planner saw'), this.gridCanvas,
            this.gridNote),
          this.bodyPanel)),
      this.plotArea);

    this.scenarioPicker.addEventListener('change', () => this.selectScenario(this.scenarioPicker.value));
    this.methodPicker.addEventListener('change', () => this.selectMethod(this.methodPicker.value));
    this.layout.querySelector('input').addEventListener('change', (e) => {
      this.sideBySide = e.target.checked;
      this.layoutMaps();
    });
    this.play.addEventListener('click', () => this.setPlaying(!this.playing));
    this.speedPicker.addEventListener('change', () => { this.speed = Number(this.speedPicker.value); });
    this.scrubber.addEventListener('input', () => { this.setPlaying(false); this.setTime(Number(this.scrubber.value)); });
    document.addEventListener('keydown', (e) => {
      if (e.target.tagName === 'SELECT') return;
      if (e.key === ' ') { e.preventDefault(); this.setPlaying(!this.playing); }
      if (e.key === 'ArrowRight') this.setTime(this.time + 0.4);
      if (e.key === 'ArrowLeft') this.setTime(this.time - 0.4);
    });
    window.addEventListener('resize', () => this.layoutMaps());
    this.plots = new Plots(this.plotArea, (t) => { this.setPlaying(false); this.setTime(t); });
    this.plotWidth = this.plotArea.clientWidth;  // measured once: each forced layout costs the opening
    window.addEventListener('resize', () => {
      this.plotWidth = this.plotArea.clientWidth;
      if (this.focus) this.plots.setEpisode(this.focus.episode, this.plotWidth);
    });
  }

  async selectScenario(key) {
    const scenario = this.index.scenarios.find((s) => s.key === key);
    if (!scenario) throw new ViewerDataError(`no scenario "${key}" in this page`);
    const episodes = [];
    await Promise.all(scenario.episodes.filter((entry) => !this.decoded.has(entry.blob)).map(async (entry) => {
      this.decoded.set(entry.blob, await decodeEpisode(this.blobs, entry, scenario));
    }));
    for (const entry of scenario.episodes) {
      const label = entry.trial ? `${entry.method} (trial ${entry.trial})` : entry.method;
      episodes.push({ entry, label, episode: this.decoded.get(entry.blob), color: this.colors.get(entry.method) });
    }
    this.scenario = scenario;
    this.episodes = episodes;
    this.scenarioPicker.value = key;
    this.methodPicker.textContent = '';
    this.methodBoxes.textContent = '';
    for (const e of episodes) {
      this.methodPicker.append(element('option', { value: e.label }, `${e.label}: ${e.entry.outcome}`));
      const box = element('input', { type: 'checkbox', 'data-method': e.label });
      box.checked = !this.hidden.has(e.label);
      box.addEventListener('change', () => {
        if (box.checked) this.hidden.delete(e.label); else this.hidden.add(e.label);
        this.layoutMaps();
      });
      const swatch = element('span', { class: 'swatch' });
      swatch.style.background = e.color;
      this.methodBoxes.append(element('label', { class: 'method' }, box, swatch, e.label));
    }
    const keep = this.focus && episodes.find((e) => e.label === this.focus.label);
    this.duration = Math.max(...episodes.map((e) => episodeDuration(e.episode)));
    this.scrubber.max = this.duration;
    this.selectMethod((keep || episodes[0]).label);
    this.setTime(Math.min(this.time, this.duration));
  }

  selectMethod(label) {
    const focus = this.episodes.find((e) => e.label === label);
    if (!focus) throw new ViewerDataError(`no method "${label}" on scenario ${this.scenario.key}`);
    this.focus = focus;
    this.methodPicker.value = label;
    this.plots.setEpisode(focus.episode, this.plotWidth);
    const body = focus.episode.body;
    this.bodyPanel.style.display = body ? '' : 'none';
    if (body && !this.BodyView) throw new ViewerDataError('this page lacks the 3-D view\'s script for its MuJoCo episodes');
    if (body) {
      if (!this.bodyView) this.bodyView = new this.BodyView(this.bodyCanvas);
      this.bodyView.setEpisode(this.scenario, focus.episode, this.index.goal_tolerance);
    }
    this.layoutMaps();
  }

  layoutMaps() {
    if (!this.episodes) return;
    const shown = this.episodes.filter((e) => !this.hidden.has(e.label) || e === this.focus);
    const bounds = worldBounds(this.scenario, shown.map((e) => e.episode));
    const panes = this.sideBySide ? shown.map((e) => [e]) : [shown];
    this.mapArea.textContent = '';
    this.mapArea.classList.toggle('side-by-side', this.sideBySide);
    const canvases = panes.map((episodes) => {
      const canvas = element('canvas', { class: 'map' });
      const pane = element('div', { class: 'map-pane' }, canvas);
      if (this.sideBySide) pane.prepend(element('div', { class: 'pane-title' }, episodes[0].label));
      this.mapArea.append(pane);
      return canvas;
    });
    const sizes = canvases.map((c) => [c.clientWidth || 600, c.clientHeight || 600]);  // one layout for all
    this.maps = panes.map((episodes, n) => {
      const view = new MapView(canvases[n]);
      view.setScene(this.scenario, episodes, bounds, this.index, ...sizes[n]);
      // Each pane details its own method; the overlay details the focused one.
      view.focusOf = this.sideBySide ? episodes[0] : this.focus;
      return view;
    });
    this.draw();
  }

  setPlaying(playing) {
    if (playing && this.time >= this.duration) this.time = 0;
    this.playing = playing;
    this.play.textContent = playing ? 'Pause' : 'Play';
    if (playing) {
      let last = performance.now();
      const tick = (now) => {
        if (!this.playing) return;
        this.setTime(this.time + this.speed * (now - last) / 1000);
        last = now;
        if (this.time >= this.duration) this.setPlaying(false); else requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    }
  }

  setTime(t) {
    this.time = Math.max(0, Math.min(t, this.duration || 0));
    this.scrubber.value = this.time;
    this.draw();
  }

  draw() {
    if (!this.maps) return;
    const t = this.time;
    for (const map of this.maps) map.draw(t, map.focusOf);
    const e = this.focus.episode, p = e.path, s = e.step, v = e.solve;
    const i = sampleAt(p.t, t), k = sampleAt(s.t, t), j = v.t.length ? sampleAt(v.t, t) : -1;
    // Text is set only where it changed: each change costs the page a layout.
    const set = (key, text) => { if (this.readouts[key].textContent !== text) this.readouts[key].textContent = text; };
    set('time', `${t.toFixed(2)} s`);
    set('step', `${s.t.length ? k : '-'} of ${this.focus.entry.steps}`);
    set('position', `(${p.x[i].toFixed(3)}, ${p.y[i].toFixed(3)}) m`);
    set('heading', `${p.heading[i].toFixed(3)} rad`);
    set('subgoal', `d_c ${s.d_c[k].toFixed(3)} m, phi_c ${s.phi_c[k].toFixed(3)} rad`);
    set('mpc', j >= 0 ? `${v.status[j]}, ${v.solve_us[j].toFixed(0)} us, ${v.half_planes[j].length} half-planes` : '-');
    set('outcome', `${this.focus.entry.outcome} after ${this.focus.entry.time_s.toFixed(1)} s`);
    if (this.gridShown !== e || this.gridStep !== k) {  // the grid changes once per step
      this.drawGrid(e, k);
      this.gridShown = e;
      this.gridStep = k;
    }
    if (this.bodyView && e.body) this.bodyView.draw(t);
    this.plots.setTime(t);
    api.time = t;
  }

  drawGrid(episode, k) {
    const cells = this.index.grid.cells;
    const grid = gridCells(episode, k, cells);
    const g = this.gridCanvas.getContext('2d');
    const size = this.gridCanvas.width / cells;
    g.fillStyle = '#fff';
    g.fillRect(0, 0, this.gridCanvas.width, this.gridCanvas.height);
    if (!grid) {
      this.gridNote.textContent = 'not recorded (trajectory format 1)';
      return;
    }
    this.gridNote.textContent = 'robot looks up; row 0 is 4.5 m ahead';
    g.fillStyle = '#333';
    for (let row = 0; row < cells; ++row)
      for (let col = 0; col < cells; ++col)
        if (grid[row * cells + col]) g.fillRect(col * size, row * size, size, size);
    // The robot's cell: 4.5 m ahead of it is row 0, 1.5 m behind the last row.
    const ahead = this.index.grid.ahead / this.index.grid.cell_m;
    g.fillStyle = this.focus.color;
    g.beginPath(); g.arc(this.gridCanvas.width / 2, ahead * size, 4, 0, 2 * Math.PI); g.fill();
  }
}

async function main() {
  const begin = performance.now();
  const style = document.createElement('style');
  style.textContent = uPlotCss + css;
  document.head.append(style);
  try {
    const { index, blobs } = readIndex(document);
    const viewer = new Viewer(index, blobs);
    // The 3-D view's script (three.js) is in the page only when it has MuJoCo episodes.
    viewer.BodyView = window.carrotBodyView;
    await viewer.selectScenario(index.scenarios[0].key);
    Object.assign(api, {
      viewer,
      setTime: (t) => viewer.setTime(t),
      selectScenario: (key) => viewer.selectScenario(key),
      selectMethod: (label) => viewer.selectMethod(label),
      setSideBySide: (on) => { document.getElementById('side-by-side').checked = on; viewer.sideBySide = on; viewer.layoutMaps(); },
      state: () => ({ time: viewer.time, scenario: viewer.scenario.key, method: viewer.focus.label, duration: viewer.duration }),
    });
    api.openMs = performance.now() - begin;      // this script: decode and first drawing
    api.readyAtMs = performance.now();           // since navigation start: the whole opening
    api.ready = true;
  } catch (e) {
    showError(e instanceof ViewerDataError ? e.message : `unexpected error: ${e.message}`);
    if (!(e instanceof ViewerDataError)) console.error(e);
  }
}

main();
