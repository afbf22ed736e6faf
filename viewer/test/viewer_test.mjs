// Browser test of a carrot view page, in Debian's Chromium driven headless by playwright-core.
//   node viewer_test.mjs PAGE.html TRACES_DIR OUT_DIR [--min-fps N] [--max-open-ms N] [--expect-3d 1]
// The opening time and the scrubbing frame rate are measured and printed (goals: under 1 s, 60 fps);
// they fail the test only when --max-open-ms / --min-fps are given (timings are not tests here).
// TRACES_DIR holds the trajectory files the page was built from (an evaluation's
// traces/<method>/<suite>/*.json, or a run --out folder): the readouts are checked against them,
// not against the page's own data. --expect-3d 1: the page must show the MuJoCo body. Prints one JSON line
// of measurements; exits 1 with the reasons when a check fails.
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const at = args.indexOf(name);
  return at >= 0 ? Number(args[at + 1]) : fallback;
};
const [pagePath, tracesDir, outDir] = args;
if (!pagePath || !tracesDir || !outDir) {
  console.error('usage: node viewer_test.mjs PAGE.html TRACES_DIR OUT_DIR [--min-fps N] [--max-open-ms N]');
  process.exit(2);
}
const minFps = option('--min-fps', 0);
const maxOpenMs = option('--max-open-ms', Infinity);
const expect3d = option('--expect-3d', 0) === 1;
const browserPath = process.env.CARROT_CHROMIUM || '/usr/bin/chromium';
fs.mkdirSync(outDir, { recursive: true });

const failures = [];
const expect = (ok, message) => { if (!ok) failures.push(message); };

// Expected values straight from the trajectory files: method -> scenario -> trace.
function loadTraces(dir) {
  const traces = new Map();
  const walk = (d) => {
    for (const entry of fs.readdirSync(d, { withFileTypes: true })) {
      const p = path.join(d, entry.name);
      if (entry.isDirectory()) walk(p);
      else if (entry.name.includes('-trial0.json')) {
        const trace = JSON.parse(fs.readFileSync(p, 'utf8'));
        const evaluation = path.basename(path.dirname(path.dirname(path.dirname(p)))) === 'traces';
        const method = evaluation ? path.basename(path.dirname(path.dirname(p))) : trace.planner;
        if (!traces.has(method)) traces.set(method, new Map());
        traces.get(method).set(trace.scenario, trace);
      }
    }
  };
  walk(dir);
  return traces;
}

function lastAtOrBefore(times, t) {
  let k = 0;
  while (k + 1 < times.length && times[k + 1] <= t + 1e-9) ++k;
  return k;
}

function expected(trace, t) {
  const i = lastAtOrBefore(trace.path.t, t);
  const k = lastAtOrBefore(trace.steps_detail.map((s) => s.t), t);
  return { x: trace.path.x[i], y: trace.path.y[i], d_c: trace.steps_detail[k].action.d_c,
    phi_c: trace.steps_detail[k].action.phi_c };
}

function numbers(text) {
  return (text.match(/-?\d+(\.\d+)?/g) || []).map(Number);
}

const traces = loadTraces(tracesDir);
const browser = await chromium.launch({ executablePath: browserPath, headless: true,
  args: ['--no-sandbox', '--enable-unsafe-swiftshader'] });
const results = {};
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1300 } });
  const consoleErrors = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));

  const url = 'file://' + path.resolve(pagePath);
  await page.goto(url);
  await page.waitForFunction(() => window.carrotViewer && (window.carrotViewer.ready || window.carrotViewer.error),
    null, { timeout: 20000 });
  const opened = await page.evaluate(() => ({ error: window.carrotViewer.error, openMs: window.carrotViewer.openMs }));
  if (opened.error) throw new Error(`the page shows an error: ${opened.error}`);
  // From navigation start to the first drawn scenario (HTML and script parsing, decoding, first frame).
  results.open_ms = await page.evaluate(() => window.carrotViewer.readyAtMs);
  results.script_ms = opened.openMs;
  results.page_bytes = fs.statSync(pagePath).size;
  expect(results.open_ms < maxOpenMs, `opening took ${results.open_ms.toFixed(0)} ms (limit ${maxOpenMs} ms)`);

  const state = await page.evaluate(() => window.carrotViewer.state());
  const methods = await page.$$eval('#method-picker option', (o) => o.map((x) => x.value));
  const scenarios = await page.$$eval('#scenario-picker option', (o) => o.map((x) => x.value));
  results.methods = methods.length;
  results.scenarios = scenarios.length;

  const readouts = async () => page.evaluate(() => Object.fromEntries(
    ['time', 'position', 'subgoal', 'step', 'mpc'].map((k) => [k, document.getElementById(`readout-${k}`).textContent])));
  const mapPixels = async () => page.locator('canvas.map').first().screenshot();

  // Scrub: the readouts follow the trace and the map's pixels change.
  const scenarioName = state.scenario.split('/').slice(1).join('/');
  const checkReadouts = async (method, t) => {
    const trace = traces.get(method)?.get(scenarioName);
    if (!trace) { failures.push(`no trace of ${method} on ${scenarioName} in ${tracesDir}`); return; }
    const r = await readouts();
    const want = expected(trace, t);
    const [x, y] = numbers(r.position), [dc, phic] = numbers(r.subgoal);
    expect(Math.abs(numbers(r.time)[0] - t) < 0.006, `${method} t=${t}: time readout "${r.time}"`);
    expect(Math.abs(x - want.x) < 2e-3 && Math.abs(y - want.y) < 2e-3,
      `${method} t=${t}: position readout "${r.position}", trace (${want.x}, ${want.y})`);
    expect(Math.abs(dc - want.d_c) < 2e-3 && Math.abs(phic - want.phi_c) < 2e-3,
      `${method} t=${t}: subgoal readout "${r.subgoal}", trace (${want.d_c}, ${want.phi_c})`);
  };
  const times = [0, 0.21, 0.5, 0.83].map((f) => Math.round(f * state.duration * 100) / 100);
  let previous = null, changed = 0;
  for (const t of times) {
    await page.evaluate((t) => window.carrotViewer.setTime(t), t);
    await checkReadouts(state.method, t);
    const pixels = await mapPixels();
    if (previous && !pixels.equals(previous)) ++changed;
    previous = pixels;
  }
  expect(changed === times.length - 1, `the map changed on ${changed} of ${times.length - 1} scrubs`);
  await page.screenshot({ path: path.join(outDir, 'viewer-overlay.png') });

  // The scrubber itself (a user's drag) moves the time.
  await page.locator('#scrubber').fill(String(times[2]));
  expect(Math.abs((await page.evaluate(() => window.carrotViewer.state().time)) - times[2]) < 0.011,
    'the scrubber did not move the time');

  // A click on a plot moves the time to where it was clicked.
  {
    await page.evaluate(() => window.carrotViewer.setTime(0));
    const box = await page.locator('.plot .u-over').first().boundingBox();
    await page.mouse.move(box.x + 0.6 * box.width, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.up();
    const clicked = await page.evaluate(() => window.carrotViewer.state().time);
    expect(clicked > 0, `a click on the first plot left the time at ${clicked}`);
  }

  // Switch the focused method: the readouts follow that method's trace.
  if (methods.length > 1) {
    const other = methods[methods.length - 1];
    await page.selectOption('#method-picker', other);
    expect((await page.evaluate(() => window.carrotViewer.state().method)) === other, 'the method picker did not switch');
    const t = await page.evaluate(() => window.carrotViewer.state().time);
    await checkReadouts(other, t);
    await page.evaluate(() => window.carrotViewer.setSideBySide(true));
    const panes = await page.locator('canvas.map').count();
    expect(panes === methods.length, `side by side shows ${panes} maps for ${methods.length} methods`);
    await page.screenshot({ path: path.join(outDir, 'viewer-side-by-side.png') });
    await page.evaluate(() => window.carrotViewer.setSideBySide(false));
  }

  // Scrubbing speed: one setTime per animation frame for 3 s.
  const timing = await page.evaluate(async () => {
    const v = window.carrotViewer, duration = v.state().duration;
    const draws = [], frames = [];
    let t = 0, last = null;
    await new Promise((resolve) => {
      const begin = performance.now();
      const frame = (now) => {
        if (last !== null) frames.push(now - last);
        last = now;
        const start = performance.now();
        t = (t + duration / 180) % duration;
        v.setTime(t);
        draws.push(performance.now() - start);
        if (now - begin < 3000) requestAnimationFrame(frame); else resolve();
      };
      requestAnimationFrame(frame);
    });
    draws.sort((a, b) => a - b);
    const seconds = frames.reduce((a, b) => a + b, 0) / 1000;
    return { fps: frames.length / seconds, draw_ms_mean: draws.reduce((a, b) => a + b, 0) / draws.length,
      draw_ms_p95: draws[Math.floor(0.95 * (draws.length - 1))] };
  });
  Object.assign(results, timing);
  expect(timing.fps >= minFps, `scrubbing ran at ${timing.fps.toFixed(1)} fps (limit ${minFps})`);

  // Another scenario.
  if (scenarios.length > 1) {
    await page.selectOption('#scenario-picker', scenarios[1]);
    await page.waitForFunction((key) => window.carrotViewer.state().scenario === key, scenarios[1]);
    const focus = methods.find((m) => m.startsWith('sac-demo')) || methods[0];
    await page.selectOption('#method-picker', focus);
    await page.evaluate(() => window.carrotViewer.setTime(0.45 * window.carrotViewer.state().duration));
    await page.screenshot({ path: path.join(outDir, 'viewer-second-scenario.png') });
  }
  results.console_errors = consoleErrors.length;
  expect(consoleErrors.length === 0, `console errors: ${consoleErrors.join(' | ')}`);
  results.has_3d = await page.locator('#body-panel').isVisible();
  expect(results.has_3d === expect3d, `the 3-D view is ${results.has_3d ? 'shown' : 'hidden'}`);
  if (expect3d) {  // the biped moves with the timeline
    await page.evaluate(() => window.carrotViewer.setTime(0.2 * window.carrotViewer.state().duration));
    const before = await page.locator('#body3d').screenshot();
    await page.evaluate(() => window.carrotViewer.setTime(0.6 * window.carrotViewer.state().duration));
    const after = await page.locator('#body3d').screenshot();
    expect(!before.equals(after), 'the 3-D view did not change with the time');
    await page.screenshot({ path: path.join(outDir, 'viewer-mujoco.png') });
  }

  // A damaged page (cut short inside its episode data) shows a message, not a blank page.
  const html = fs.readFileSync(pagePath, 'utf8');
  const cut = html.indexOf('id="carrot-episode-0"') + 2000;
  const damaged = path.join(outDir, 'damaged.html');
  fs.writeFileSync(damaged, html.slice(0, cut) + '</script><script>' +
    html.slice(html.lastIndexOf('<script>') + 8));
  const page2 = await browser.newPage();
  await page2.goto('file://' + path.resolve(damaged));
  await page2.waitForFunction(() => window.carrotViewer && (window.carrotViewer.ready || window.carrotViewer.error));
  const message = await page2.locator('#error').textContent().catch(() => '');
  results.damaged_message = message;
  expect(/cut short/.test(message), `a damaged page shows "${message}"`);
} catch (e) {
  failures.push(String(e.stack || e));
} finally {
  await browser.close();
}
console.log(JSON.stringify(results));
if (results.open_ms !== undefined && results.fps !== undefined)
  console.log(`opening ${results.open_ms.toFixed(0)} ms (goal < 1000), scrubbing ${results.fps.toFixed(1)} fps ` +
    `(goal 60; headless Chromium draws at most 60), ${(results.page_bytes / 1e6).toFixed(2)} MB page`);
if (failures.length) {
  for (const f of failures) console.error('FAIL: ' + f);
  process.exit(1);
}
