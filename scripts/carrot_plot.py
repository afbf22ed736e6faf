#!/usr/bin/env python3
"""Figures and the offline report of carrot (matplotlib).

usage:
  carrot_plot.py evaluation DIR [--scenario NAME]   figures/ and report.html of `carrot evaluate --out DIR`
  carrot_plot.py training RUN [RUN ...] --out FILE  training curves of `carrot train` run folders

`carrot evaluate` and `carrot plot` run this script from a copy compiled into the binary; it can
also be run directly with Debian's python3 (python3-matplotlib; python3-markdown for report.html
tables, else they are shown as text).
"""
import argparse
import base64
import html
import json
import math
import os
import re
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import patches  # noqa: E402

FORMATS = ("png", "svg")
# One colour per method, stable across figures: model-based first, then learning methods.
KNOWN_COLOURS = {"lmpc": "tab:blue", "rrt-lmpc": "tab:orange", "nmpc": "tab:brown", "sac-demo": "tab:green",
                 "sac": "tab:red", "ppo": "tab:purple", "cql": "tab:pink"}
SPARE_COLOURS = ["tab:olive", "tab:cyan", "tab:gray", "black", "gold", "navy"]
FAILURE_MARKERS = {"collision": "X", "fall": "v", "timeout": "D"}


def fail(message):
    sys.exit(f"carrot_plot: error: {message}")


def colours_for(names):
    colours, spare = {}, iter(SPARE_COLOURS * 4)
    for name in names:
        colours[name] = KNOWN_COLOURS.get(name) or next(spare)
    return colours


def safe_name(name):
    """The folder name `carrot evaluate` uses for a method or suite."""
    return re.sub(r"[^A-Za-z0-9._-]", "_", name)


def save(fig, base):
    """Writes base.png and base.svg; returns the PNG path."""
    os.makedirs(os.path.dirname(base) or ".", exist_ok=True)
    for extension in FORMATS:
        fig.savefig(f"{base}.{extension}", dpi=120)
    plt.close(fig)
    return f"{base}.png"


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        fail(f"{path}: no such file")
    except json.JSONDecodeError as error:
        fail(f"{path}: not JSON ({error})")


# ---- training curves ------------------------------------------------------------------------

def load_training_run(folder):
    path = os.path.join(folder, "episodes.jsonl")
    rows = []
    try:
        with open(path) as f:
            for number, line in enumerate(f, 1):
                line = line.strip()
                if not line:
                    continue
                try:
                    rows.append(json.loads(line))
                except json.JSONDecodeError:
                    fail(f"{path}:{number}: not a JSON line")
    except FileNotFoundError:
        fail(f"{path}: no such file")
    return rows


def moving_mean(values, window):
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


def plot_training(runs, base, window=100):
    """runs: list of (label, episodes.jsonl rows). The paper's Fig. 5."""
    fig, (ax_reward, ax_success) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    colours = colours_for([label for label, _ in runs])
    for label, rows in runs:
        if not rows:
            continue
        episodes = [r["episode"] for r in rows]
        rewards = [r["reward"] for r in rows]
        success = [1.0 if r["outcome"] == "success" else 0.0 for r in rows]
        colour = colours[label]
        ax_reward.plot(episodes, rewards, color=colour, alpha=0.12, linewidth=0.5)
        ax_reward.plot(episodes, moving_mean(rewards, window), color=colour, label=label)
        ax_success.plot(episodes, [100 * s for s in moving_mean(success, window)], color=colour, label=label)
    ax_reward.set_ylabel("accumulated reward per episode")
    ax_reward.set_title(f"training curves (faint: every episode; lines: mean over {window} episodes)")
    ax_reward.legend(loc="lower right")
    ax_reward.grid(alpha=0.3)
    ax_success.set_ylabel(f"success rate over {window} episodes (%)")
    ax_success.set_xlabel("training episode")
    ax_success.set_ylim(-2, 102)
    ax_success.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, base)


# ---- maps -----------------------------------------------------------------------------------

def draw_scenario(ax, scenario, goal_tolerance=0.3):
    for o in scenario["obstacles"]:
        style = dict(facecolor="0.55", edgecolor="0.25", linewidth=0.6, zorder=1)
        if o["type"] == "circle":
            ax.add_patch(patches.Circle(o["center"], o["radius"], **style))
        elif o["type"] == "ellipse":
            ax.add_patch(patches.Ellipse(o["center"], 2 * o["radii"][0], 2 * o["radii"][1],
                                         angle=math.degrees(o["angle"]), **style))
        else:
            ax.add_patch(patches.Polygon(o["vertices"], closed=True, **style))
    sx, sy = scenario["start"]
    gx, gy = scenario["goal"]
    ax.plot([sx], [sy], "ks", markersize=6, zorder=5)
    ax.add_patch(patches.Circle((gx, gy), goal_tolerance, facecolor="gold", edgecolor="darkgoldenrod", zorder=2))
    ax.plot([gx], [gy], "*", color="darkgoldenrod", markersize=10, zorder=5)
    ax.set_aspect("equal", adjustable="datalim")


def scenario_extent(scenario, traces=(), margin=0.6):
    """Bounds of the scenario and of every given trace's path."""
    xs = [scenario["start"][0], scenario["goal"][0]]
    ys = [scenario["start"][1], scenario["goal"][1]]
    for trace in traces:
        xs += trace["path"]["x"]
        ys += trace["path"]["y"]
    for o in scenario["obstacles"]:
        if o["type"] == "polygon":
            xs += [v[0] for v in o["vertices"]]
            ys += [v[1] for v in o["vertices"]]
        else:
            r = o["radius"] if o["type"] == "circle" else max(o["radii"])
            xs += [o["center"][0] - r, o["center"][0] + r]
            ys += [o["center"][1] - r, o["center"][1] + r]
    return min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin


def draw_path(ax, trace, colour, label=None, footsteps=True, linewidth=1.6):
    xs, ys = trace["path"]["x"], trace["path"]["y"]
    ax.plot(xs, ys, color=colour, linewidth=linewidth, label=label, zorder=3)
    if footsteps:
        feet = [s["footstep"] for s in trace["steps_detail"]]
        if feet:
            ax.plot([f[0] for f in feet], [f[1] for f in feet], "o", color=colour, markersize=2.5,
                    markerfacecolor="white", markeredgewidth=0.8, zorder=4)
    marker = FAILURE_MARKERS.get(trace["outcome"])
    if marker and xs:
        ax.plot([xs[-1]], [ys[-1]], marker, color=colour, markersize=8, markeredgecolor="black", zorder=6)


class Evaluation:
    def __init__(self, folder):
        self.folder = folder
        self.data = load_json(os.path.join(folder, "results.json"))
        if self.data.get("format") != "carrot-evaluation":
            fail(f"{folder}/results.json: not a carrot evaluation (format '{self.data.get('format')}')")
        self.methods = [m["name"] for m in self.data["methods"]]
        self.colours = colours_for(self.methods)
        self.results = {(r["method"], r["suite"]): r for r in self.data["results"]}
        self.suites = self.data["suites"]
        self._traces = {}

    def ok(self, method, suite):
        r = self.results.get((method, suite))
        return r is not None and r["status"] == "ok"

    def trace(self, method, suite, scenario):
        key = (method, suite, scenario)
        if key not in self._traces:
            path = os.path.join(self.folder, self.data.get("traces", "traces"), safe_name(method), safe_name(suite),
                                f"{scenario}-trial0.json")
            self._traces[key] = load_json(path) if os.path.isfile(path) else None
        return self._traces[key]


def forward_speed(trace):
    p = trace["path"]
    return [vx * math.cos(h) + vy * math.sin(h) for vx, vy, h in zip(p["vx"], p["vy"], p["heading"])]


def pick_scenario(ev):
    """The scenario of the path figure: the requested one, else (preferring the unseen suite) the one
    where most methods succeed in trial 0 and their walking times differ most."""
    wanted = ev.data.get("figure_scenario") or ""
    suites = sorted(ev.suites, key=lambda s: s["name"] != "unseen")
    best, best_key = None, None
    for suite in suites:
        methods = [m for m in ev.methods if ev.ok(m, suite["name"])]
        for scenario in suite["scenarios"]:
            if wanted and scenario["name"] != wanted:
                continue
            traces = [ev.trace(m, suite["name"], scenario["name"]) for m in methods]
            traces = [t for t in traces if t]
            if not traces:
                continue
            times = [t["time_s"] for t in traces if t["outcome"] == "success"]
            key = (len(times), max(times) - min(times) if times else 0.0)
            if wanted:
                return suite, scenario
            if best_key is None or key > best_key:
                best, best_key = (suite, scenario), key
        if best and not wanted:
            return best
    return best


def plot_scenario(ev, suite, scenario, base):
    """The paper's Fig. 4: paths with footsteps, forward velocity and turning rate over time."""
    fig = plt.figure(figsize=(13, 5.8))
    grid = fig.add_gridspec(2, 2, width_ratios=[1.15, 1])
    ax_map = fig.add_subplot(grid[:, 0])
    ax_speed = fig.add_subplot(grid[0, 1])
    ax_turn = fig.add_subplot(grid[1, 1], sharex=ax_speed)
    draw_scenario(ax_map, scenario)
    drawn = []
    for method in ev.methods:
        trace = ev.trace(method, suite["name"], scenario["name"]) if ev.ok(method, suite["name"]) else None
        if not trace:
            continue
        drawn.append(trace)
        colour = ev.colours[method]
        label = f"{method} ({trace['outcome']}, {trace['time_s']:.1f} s)"
        draw_path(ax_map, trace, colour, label=label)
        ax_speed.plot(trace["path"]["t"], forward_speed(trace), color=colour, label=method)
        steps = trace["steps_detail"]
        if steps:
            times = [s["t"] for s in steps] + [trace["time_s"]]
            rates = [s["turn_rate"] for s in steps]
            ax_turn.stairs(rates, times, color=colour, label=method, baseline=None, linewidth=1.4)
    x0, x1, y0, y1 = scenario_extent(scenario, drawn)
    ax_map.set_xlim(x0, x1)
    ax_map.set_ylim(y0, y1)
    ax_map.set_xlabel("x [m]")
    ax_map.set_ylabel("y [m]")
    ax_map.set_title(f"{scenario['name']} (trial 0): CoM paths, footsteps (circles), start (square), goal (star)")
    ax_map.legend(loc="best", fontsize=8)
    ax_map.grid(alpha=0.25)
    ax_speed.set_ylabel("forward velocity [m/s]")
    ax_speed.grid(alpha=0.3)
    ax_speed.legend(loc="best", fontsize=8)
    ax_turn.set_ylabel("turning rate ω [rad/s]")
    ax_turn.set_xlabel("time [s]")
    ax_turn.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, base)


def plot_suite_grid(ev, suite, base):
    """Every scenario of a suite with each method's trial-0 path; failures marked at their end."""
    scenarios = suite["scenarios"]
    columns = min(10, max(1, math.ceil(math.sqrt(len(scenarios) * 2))))
    rows = math.ceil(len(scenarios) / columns)
    height = 2.1 * rows + 0.8
    fig, axes = plt.subplots(rows, columns, figsize=(2.1 * columns, height), squeeze=False)
    methods = [m for m in ev.methods if ev.ok(m, suite["name"])]
    for ax in axes.flat:
        ax.set_axis_off()
    for ax, scenario in zip(axes.flat, scenarios):
        ax.set_axis_on()
        draw_scenario(ax, scenario)
        traces = []
        for method in methods:
            trace = ev.trace(method, suite["name"], scenario["name"])
            if trace:
                traces.append(trace)
                draw_path(ax, trace, ev.colours[method], footsteps=False, linewidth=1.0)
        x0, x1, y0, y1 = scenario_extent(scenario, traces, margin=0.3)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(scenario["name"], fontsize=7)
    handles = [plt.Line2D([], [], color=ev.colours[m], label=m) for m in methods]
    handles += [plt.Line2D([], [], marker=marker, color="0.3", linestyle="", label=outcome)
                for outcome, marker in FAILURE_MARKERS.items()]
    fig.suptitle(f"suite {suite['name']}: trial-0 CoM paths (equal aspect; each cell spans its own scenario)",
                 y=1 - 0.08 / height, va="top", fontsize=10)
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 1 - 0.32 / height),
               ncol=min(len(handles), 10), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.75 / height))
    return save(fig, base)


def plot_success(ev, base):
    """Success rate and accumulated reward per method and suite, with the std over trials."""
    suites = [s["name"] for s in ev.suites]
    methods = ev.methods
    width = 0.8 / max(1, len(suites))
    fig, (ax_success, ax_reward) = plt.subplots(1, 2, figsize=(max(8, 1.6 * len(methods) * 2), 4.2))
    for k, suite in enumerate(suites):
        xs, success, success_std, reward, reward_std = [], [], [], [], []
        for i, method in enumerate(methods):
            r = ev.results.get((method, suite))
            if not r or r["status"] != "ok":
                continue
            xs.append(i + (k - (len(suites) - 1) / 2) * width)
            success.append(100 * r["success_rate"])
            success_std.append(100 * r["success_rate_std"])
            reward.append(r["accumulated_reward"])
            reward_std.append(r["accumulated_reward_std"])
        ax_success.bar(xs, success, width, yerr=success_std, capsize=3, label=suite)
        ax_reward.bar(xs, reward, width, yerr=reward_std, capsize=3, label=suite)
    for ax, label in ((ax_success, "success rate [%]"), (ax_reward, "accumulated reward per episode")):
        ax.set_xticks(range(len(methods)))
        ax.set_xticklabels([m if any(ev.ok(m, s) for s in suites) else f"{m}\n(failed)" for m in methods],
                           rotation=20)
        ax.set_ylabel(label)
        ax.grid(axis="y", alpha=0.3)
        ax.legend(title="suite", fontsize=8)
        ax.axhline(0, color="black", linewidth=0.6)
    ax_success.set_ylim(0, 105)
    failed = [f"{r['method']} on {r['suite']}" for r in ev.data["results"] if r["status"] != "ok"]
    title = "success and reward (error bars: std over trials)"
    if failed:
        title += "; failed: " + ", ".join(failed)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return save(fig, base)


def plot_robustness(data, disturbance, base):
    """Success, and collisions plus falls, against the level of one disturbance, per method."""
    rows = [r for r in data["rows"] if r["disturbance"] == disturbance["name"] and r["status"] == "ok"]
    methods = [m for m in data["methods"] if any(r["method"] == m for r in rows)]
    colours = colours_for(methods)
    fig, (ax_success, ax_failures) = plt.subplots(1, 2, figsize=(10, 3.8))
    for method in methods:
        mine = sorted((r for r in rows if r["method"] == method), key=lambda r: r["level"])
        levels = [r["level"] for r in mine]
        ax_success.plot(levels, [100 * r["success_rate"] for r in mine], marker="o", color=colours[method],
                        label=method)
        ax_failures.plot(levels, [100 * (r["collisions"] + r["falls"]) / max(1, r["episodes"]) for r in mine],
                         marker="o", color=colours[method], label=method)
        ax_failures.plot(levels, [100 * r["collisions"] / max(1, r["episodes"]) for r in mine], marker="x",
                         linestyle=":", color=colours[method])
    unit = disturbance["unit"]
    for ax, label in ((ax_success, "success [%]"), (ax_failures, "collisions + falls (solid), collisions (dotted) [%]")):
        ax.set_xlabel(f"{disturbance['name']} level [{unit}]")
        ax.set_ylabel(label, fontsize=9)
        ax.set_ylim(-3, 103)
        ax.grid(alpha=0.3)
    ax_success.axhline(80, color="0.5", linewidth=0.8, linestyle="--")
    ax_success.legend(fontsize=8)
    fig.suptitle("\n".join(textwrap.wrap(f"{disturbance['name']}: {disturbance['description']} (suite {data['suite']}, "
                 f"{data['walker']} walker, {data['trials']} trials)", 120)), fontsize=9)
    fig.tight_layout()
    return save(fig, base)


# ---- report ---------------------------------------------------------------------------------

def markdown_to_html(text):
    try:
        import markdown  # Debian: python3-markdown
        return markdown.markdown(text, extensions=["tables"])
    except ImportError:
        return f"<pre>{html.escape(text)}</pre>"


def write_report(folder, figures):
    with open(os.path.join(folder, "results.md")) as f:
        text = f.read()
    robustness = os.path.join(folder, "robustness.md")
    if os.path.isfile(robustness):  # carrot evaluate --disturbances
        with open(robustness) as f:
            text += "\n" + f.read()
    tables = markdown_to_html(text)
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>carrot evaluation</title><style>",
             "body{font-family:sans-serif;max-width:1300px;margin:2em auto;padding:0 1em;color:#222}",
             "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;"
             "text-align:right}th{background:#eee}td:first-child{text-align:left}"
             "img{max-width:100%;border:1px solid #ddd}figure{margin:2em 0}figcaption{color:#555}",
             "</style></head><body>"]
    viewers = sorted(name for name in os.listdir(folder) if name.startswith("viewer-") and name.endswith(".html"))
    if viewers:  # written by carrot evaluate (carrot view), one per suite
        links = ", ".join(f"<a href='{html.escape(name)}'>{html.escape(name[7:-5])}</a>" for name in viewers)
        parts.append(f"<p>Watch the episodes in the interactive viewer: {links}.</p>")
    parts += [tables, "<h2>Figures</h2>"]
    for path, caption in figures:
        with open(path, "rb") as f:
            data = base64.b64encode(f.read()).decode("ascii")
        parts.append(f"<figure><img alt='{html.escape(caption)}' src='data:image/png;base64,{data}'>"
                     f"<figcaption>{html.escape(caption)} (<code>{html.escape(os.path.relpath(path, folder))}"
                     "</code>, also as SVG)</figcaption></figure>")
    parts.append("</body></html>")
    report = os.path.join(folder, "report.html")
    with open(report + ".tmp", "w") as f:
        f.write("\n".join(parts))
    os.replace(report + ".tmp", report)
    return report


def evaluation_command(args):
    ev = Evaluation(args.folder)
    if args.scenario:
        ev.data["figure_scenario"] = args.scenario
    figures_dir = os.path.join(args.folder, "figures")
    figures = [(plot_success(ev, os.path.join(figures_dir, "success")),
                "Success rate and accumulated reward of every method on every suite.")]
    picked = pick_scenario(ev)
    if picked:
        suite, scenario = picked
        base = os.path.join(figures_dir, f"scenario-{safe_name(suite['name'])}-{safe_name(scenario['name'])}")
        figures.append((plot_scenario(ev, suite, scenario, base),
                        f"Scenario {scenario['name']} of suite {suite['name']}, trial 0: paths with footsteps, "
                        "forward velocity and turning rate of every method (the paper's Fig. 4)."))
    elif args.scenario:
        fail(f"no trace of scenario '{args.scenario}' in {args.folder}")
    for suite in ev.suites:
        base = os.path.join(figures_dir, f"suite-{safe_name(suite['name'])}")
        figures.append((plot_suite_grid(ev, suite, base),
                        f"Every scenario of suite {suite['name']} with each method's trial-0 path."))
    runs = []
    for run in ev.data.get("training_runs", []):
        if os.path.isfile(os.path.join(run["folder"], "episodes.jsonl")):
            runs.append((run["name"], load_training_run(run["folder"])))
        else:
            print(f"carrot_plot: warning: {run['folder']}/episodes.jsonl not found; "
                  f"no training curve for {run['name']}", file=sys.stderr)
    if runs:
        figures.append((plot_training(runs, os.path.join(figures_dir, "training")),
                        "Training curves of the learning methods: episode reward and success rate "
                        "against training episodes (the paper's Fig. 5)."))
    robustness = os.path.join(args.folder, "robustness.json")
    if os.path.isfile(robustness):
        data = load_json(robustness)
        for disturbance in data["disturbances"]:
            base = os.path.join(figures_dir, f"robustness-{safe_name(disturbance['name'])}")
            figures.append((plot_robustness(data, disturbance, base),
                            f"Robustness to {disturbance['name']} ({disturbance['description']}): success, "
                            "collisions and falls of every method against the level."))
    report = write_report(args.folder, figures)
    print(f"carrot_plot: wrote {len(figures)} figures (PNG and SVG) to {figures_dir} and {report}", file=sys.stderr)


def training_command(args):
    runs = []
    for folder in args.runs:
        label = os.path.basename(os.path.normpath(folder))
        config = os.path.join(folder, "config.json")
        if os.path.isfile(config):
            label = load_json(config).get("algo", label)
        runs.append((label, load_training_run(folder)))
    base, extension = os.path.splitext(args.out)
    if extension not in ("", ".png", ".svg"):
        fail(f"--out {args.out}: give a .png or .svg name")
    path = plot_training(runs, base, args.window)
    print(f"carrot_plot: wrote {path} and {base}.svg", file=sys.stderr)


def write_animation(args, manifest, count, period):
    """Every frame, scaled, as an animated GIF playing at --speed times real time."""
    from PIL import Image
    if args.speed <= 0 or not 0 < args.scale <= 1:
        fail("--speed must be positive and --scale in (0, 1]")
    images = []
    for index in range(count):
        path = os.path.join(args.folder, f"frame-{index:05d}.png")
        if not os.path.isfile(path):
            fail(f"{path}: missing (frames.json lists {count})")
        with Image.open(path) as image:
            size = (max(1, round(image.width * args.scale)), max(1, round(image.height * args.scale)))
            images.append(image.convert("RGB").resize(size, Image.LANCZOS).quantize(colors=128))
    duration_ms = max(20, round(1000.0 * period / args.speed))
    images[0].save(args.out, save_all=True, append_images=images[1:], duration=duration_ms, loop=0, optimize=True)
    print(f"carrot_plot: wrote {args.out} ({count} frames, {duration_ms} ms each, "
          f"{manifest.get('scenario', '?')})", file=sys.stderr)


def frames_command(args):
    manifest_path = os.path.join(args.folder, "frames.json")
    if not os.path.isfile(manifest_path):
        fail(f"{manifest_path}: not found (write frames with `carrot run --walker mujoco ... --frames DIR`)")
    manifest = load_json(manifest_path)
    count = manifest.get("frames", 0)
    period = manifest.get("frame_period_s", 0.0)
    if count < 1:
        fail(f"{manifest_path}: no frames")
    base, extension = os.path.splitext(args.out)
    if extension not in ("", ".png", ".gif"):
        fail(f"--out {args.out}: give a .png (contact sheet) or .gif (animation) name")
    if extension == ".gif":
        write_animation(args, manifest, count, period)
        return
    if args.count < 1:
        fail("--count must be at least 1")
    import matplotlib.image as mpimg
    shown = min(args.count, count)
    picks = sorted({round(i * (count - 1) / max(1, shown - 1)) for i in range(shown)})
    columns = min(3, len(picks))
    rows = (len(picks) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(3.3 * columns, 2.6 * rows + 0.4), squeeze=False)
    for ax in axes.flat:
        ax.axis("off")
    for ax, index in zip(axes.flat, picks):
        path = os.path.join(args.folder, f"frame-{index:05d}.png")
        if not os.path.isfile(path):
            fail(f"{path}: missing (frames.json lists {count})")
        ax.imshow(mpimg.imread(path))
        ax.set_title(f"t = {index * period:.1f} s", fontsize=8)
    title = args.title or (f"{manifest.get('planner', '?')} on {manifest.get('scenario', '?')} in the MuJoCo walker "
                           f"({manifest.get('outcome', '?')}, {manifest.get('time_s', 0.0):.1f} s)")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(base + ".png", dpi=args.dpi)
    plt.close(fig)
    print(f"carrot_plot: wrote {base}.png ({len(picks)} of {count} frames)", file=sys.stderr)


def main():
    parser = argparse.ArgumentParser(prog="carrot plot", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    evaluation = sub.add_parser("evaluation", help="figures and report.html of a `carrot evaluate` folder")
    evaluation.add_argument("folder")
    evaluation.add_argument("--scenario", help="scenario of the path / velocity / turn-rate figure")
    training = sub.add_parser("training", help="training curves of run folders")
    training.add_argument("runs", nargs="+")
    training.add_argument("--out", required=True, help="figure file (.png; an .svg is written beside it)")
    training.add_argument("--window", type=int, default=100, help="moving-average window, episodes")
    frames = sub.add_parser("frames", help="a contact sheet of `carrot run --frames DIR` frames")
    frames.add_argument("folder")
    frames.add_argument("--out", required=True, help="a .png contact sheet or a .gif animation of every frame")
    frames.add_argument("--count", type=int, default=6, help="frames shown, evenly spaced over the episode")
    frames.add_argument("--title", help="figure title (default: planner, scenario, outcome)")
    frames.add_argument("--dpi", type=int, default=100)
    frames.add_argument("--speed", type=float, default=1.0, help=".gif: playback speed, times real time")
    frames.add_argument("--scale", type=float, default=0.5, help=".gif: image size, fraction of the frames'")
    args = parser.parse_args()
    if args.command == "evaluation":
        evaluation_command(args)
    elif args.command == "frames":
        frames_command(args)
    else:
        training_command(args)


if __name__ == "__main__":
    main()
