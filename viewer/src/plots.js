// Time series of the focused episode (uPlot), their cursors following the timeline; a click
// on a plot moves the timeline there.
import uPlot from 'uplot';
import { sampleAt } from './data.js';

function forwardVelocity(p) {
  return p.t.map((_, i) => p.vx[i] * Math.cos(p.heading[i]) + p.vy[i] * Math.sin(p.heading[i]));
}

function series(label, stroke, extra = {}) {
  return { label, stroke, width: 1.5, ...extra };
}

export class Plots {
  constructor(container, onPick) {
    this.container = container;
    this.onPick = onPick;
    this.charts = [];
  }

  // `width`: the plots' CSS width, measured by the caller.
  setEpisode(episode, width) {
    for (const chart of this.charts) chart.destroy();
    this.container.textContent = '';
    const p = episode.path, s = episode.step, v = episode.solve;
    const turn = p.t.map((t) => s.turn_rate[sampleAt(s.t, t)]);
    width = Math.max(320, width - 10);
    const make = (title, data, list, yLabel) => {
      const element = document.createElement('div');
      element.className = 'plot';
      this.container.appendChild(element);
      const chart = new uPlot({
        title, width, height: 150,
        scales: { x: { time: false } },
        axes: [{ label: 't (s)', size: 30 }, { label: yLabel, size: 50 }],
        cursor: { drag: { x: false, y: false }, points: { show: false } },
        legend: { live: false },
        series: [{ label: 't' }, ...list],
      }, data, element);
      chart.over.addEventListener('mousedown', () => {
        const left = chart.cursor.left;
        if (left != null && left >= 0) this.onPick(chart.posToVal(left, 'x'));
      });
      this.charts.push(chart);
    };
    make('Walking', [p.t, forwardVelocity(p), turn],
      [series('forward velocity (m/s)', '#1f77b4'), series('turning rate (rad/s)', '#d62728')], 'm/s, rad/s');
    const terms = ['goal', 'heading', 'action', 'velocity', 'obstacle', 'terminal', 'total'];
    const colors = ['#2ca02c', '#9467bd', '#8c564b', '#17becf', '#d62728', '#ff7f0e', '#111111'];
    make('Reward terms per step', [s.t, ...terms.map((term) => s['r_' + term])],
      terms.map((term, i) => series(term, colors[i], term === 'total' ? { width: 2 } : {})), 'reward');
    if (v.t.length) {
      const flagged = v.solve_us.map((us, i) => (v.status[i] === 'optimal' ? null : us));
      make('MPC solves', [v.t, v.solve_us, flagged],
        [series('solve time (us)', '#555555'),
          series('not optimal (status in the readout)', '#d62728',
            { width: 0, points: { show: true, size: 6, fill: '#d62728' } })], 'us');
    }
  }

  setTime(t) {
    for (const chart of this.charts) {
      const left = chart.valToPos(t, 'x');
      chart.setCursor({ left, top: 5 }, false);
    }
  }
}
