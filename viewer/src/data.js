// The page's data: an index of scenarios and their episodes (plain JSON), and one element per
// episode holding base64 of its zlib-deflated JSON, read and decoded when its scenario is first
// shown. Field names: docs/viewer.md.

import { strFromU8, unzlibSync } from 'fflate';

export class ViewerDataError extends Error {}

export function readIndex(document) {
  const element = document.getElementById('carrot-index');
  if (!element) throw new ViewerDataError('this page holds no carrot data (was it cut short?)');
  let index;
  try {
    index = JSON.parse(element.textContent);
  } catch (e) {
    throw new ViewerDataError(`the scenario index is not valid JSON (${e.message}); the page was cut short or damaged`);
  }
  if (index.format !== 'carrot-view') throw new ViewerDataError(`unknown data format "${index.format}"`);
  if (!Array.isArray(index.scenarios) || index.scenarios.length === 0)
    throw new ViewerDataError('the page lists no scenarios');
  const blobs = (n) => document.getElementById(`carrot-episode-${n}`)?.textContent;
  return { index, blobs };
}

// zlib (RFC 1950) inflation with fflate: synchronous, and several times faster here than the
// browser's DecompressionStream for the many small blobs of a page.
function inflate(base64) {
  const binary = atob(base64);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return strFromU8(unzlibSync(bytes));
}

const required = {
  path: ['t', 'x', 'y', 'vx', 'vy', 'heading'],
  step: ['t', 'com_x', 'com_y', 'heading', 'right', 'stance_foot_x', 'stance_foot_y', 'target_x', 'target_y',
    'd_c', 'phi_c', 'footstep_x', 'footstep_y', 'turn_rate', 'grid'],
  solve: ['t', 'step', 'solve_us', 'status', 'footsteps', 'half_planes'],
};

function check(episode, where) {
  for (const [group, keys] of Object.entries(required)) {
    if (!episode[group]) throw new ViewerDataError(`${where}: no "${group}" data`);
    for (const key of keys)
      if (!Array.isArray(episode[group][key])) throw new ViewerDataError(`${where}: ${group}.${key} is missing`);
  }
  if (episode.path.t.length === 0) throw new ViewerDataError(`${where}: the path is empty`);
}

export async function decodeEpisode(blobs, entry, scenario) {
  const where = `episode ${entry.method} of ${scenario.key}`;
  const blob = blobs(entry.blob);
  if (typeof blob !== 'string') throw new ViewerDataError(`${where}: its data is missing (the page was cut short?)`);
  let text;
  try {
    text = inflate(blob.trim());
  } catch (e) {
    throw new ViewerDataError(`${where}: its data cannot be decompressed (${e.message}); the page was cut short or damaged`);
  }
  let episode;
  try {
    episode = JSON.parse(text);
  } catch (e) {
    throw new ViewerDataError(`${where}: its data is not valid JSON (${e.message})`);
  }
  check(episode, where);
  return episode;
}

// Index of the last sample with times[i] <= t (0 before the first).
export function sampleAt(times, t) {
  let lo = 0, hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

// The occupancy grid of step k as 0/1 cells (row-major, 64 x 64), or null when not recorded.
export function gridCells(episode, k, cells) {
  const text = episode.step.grid[k];
  if (!text) return null;
  const bytes = atob(text);
  const out = new Uint8Array(cells * cells);
  for (let i = 0; i < out.length; ++i) out[i] = (bytes.charCodeAt(i >> 3) >> (i & 7)) & 1;
  return out;
}

export function episodeDuration(episode) {
  return episode.path.t[episode.path.t.length - 1];
}
