"""The `report` subcommand: charts, tables and image grids from sweep results.

Writes into --out:
  pareto.png        error against frame time, log-log, one point per setting, coloured by method,
                    the Pareto front (no other point is both faster and more accurate) as a line,
                    the reference's noise floor as a dashed line; one panel per scene
  passes.png        per-pass GPU time of every point, stacked, one panel per scene
  grid_<scene>.jpg  the reference, then each method's most accurate point with its error map(s)
                    (JPEG: photographic content, a tenth of the PNG size)
  report.md         the charts, per-scene point tables, equal-time and equal-error tables and picks
"""

import math
import os

import numpy as np

from . import exr
from .errors import ToolkitError
from .pick import METRIC_CHOICES, pick_scene, point_error, point_time
from .render_job import resolve
from .sweep import load_results
from .tonemap import auto_exposure_scale, ldr_display


def add_arguments(parser):
    parser.add_argument("results", nargs="+", help="sweep results.json files (or their folders)")
    parser.add_argument("--out", help="output folder (default: <first results folder>/report)")
    parser.add_argument("--metric", default="full.hdr_flip", choices=METRIC_CHOICES, help="error on the charts")
    parser.add_argument("--margin", type=float, default=0.05, help="margin of the picks in the report (see pick)")
    parser.add_argument("--budgets-ms", help="comma-separated frame-time budgets of the equal-time table "
                                             "(default: quartiles of the measured times)")
    parser.add_argument("--targets", help="comma-separated error targets of the equal-error table "
                                          "(default: quartiles of the measured errors)")
    parser.add_argument("--title", default="Speed against accuracy", help="heading of report.md")
    parser.add_argument("--table", action="store_true", help="print a table instead of JSON")


def _numbers(text, what):
    if text is None:
        return None
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise ToolkitError(f"{what}: '{text}' is not a comma-separated list of numbers") from None
    if not values or not all(math.isfinite(v) and v > 0 for v in values):
        raise ToolkitError(f"{what}: values must be positive numbers")
    return sorted(values)


def method_colours(methods):
    """One colour per method, in the order given (the sweep file's)."""
    import matplotlib

    palette = matplotlib.colormaps["tab10"]
    return {m: palette(i % 10) for i, m in enumerate(dict.fromkeys(methods))}


def pareto_front(pairs):
    """Indices of the non-dominated (time, error) pairs, sorted by time."""
    order = sorted(range(len(pairs)), key=lambda i: (pairs[i][0], pairs[i][1]))
    front, best = [], math.inf
    for i in order:
        if pairs[i][1] < best:
            front.append(i)
            best = pairs[i][1]
    return front


def _round2(value):
    if value <= 0:
        return value
    digits = 1 - int(math.floor(math.log10(value)))
    return round(value, digits)


def _quartiles(values):
    values = sorted(values)
    picks = {_round2(float(np.quantile(values, q))) for q in (0.25, 0.5, 0.75)} | {_round2(values[-1])}
    return sorted(v for v in picks if v > 0)


def equal_time(points, metric, budgets):
    """{method: [best error within each budget or None]}."""
    table = {}
    for method in _methods(points):
        mine = [p for p in points if p["method"] == method]
        table[method] = [min((point_error(p, metric) for p in mine if point_time(p) <= b), default=None)
                         for b in budgets]
    return table


def equal_error(points, metric, targets):
    """{method: [lowest frame time reaching each error target or None]}."""
    table = {}
    for method in _methods(points):
        mine = [p for p in points if p["method"] == method]
        table[method] = [min((point_time(p) for p in mine if point_error(p, metric) <= t), default=None)
                         for t in targets]
    return table


def _methods(points):
    """The methods of the points in the order they first appear: the sweep file's order."""
    return list(dict.fromkeys(p["method"] for p in points))


def _usable(points, metric):
    return [p for p in points if p.get("status") == "ok" and point_error(p, metric) is not None
            and point_time(p) is not None and point_time(p) > 0]


def _panel_grid(count):
    cols = min(3, count)
    rows = int(math.ceil(count / cols))
    return rows, cols


def _plain_log_ticks(ax):
    """Log axes labelled 1, 2, 5, 10, 20, ... instead of overlapping 3x10^1-style minor labels."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_formatter(NullFormatter())


def chart_pareto(by_scene, metric, colours, noise_floors, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows, cols = _panel_grid(len(by_scene))
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.2 * rows), squeeze=False)
    for ax, (scene, points) in zip(axes.flat, by_scene.items()):
        usable = [p for p in _usable(points, metric) if point_error(p, metric) > 0]
        for method in _methods(usable):
            mine = [p for p in usable if p["method"] == method]
            ax.scatter([point_time(p) for p in mine], [point_error(p, metric) for p in mine], color=colours[method],
                       label=method, s=28, zorder=3)
        if usable:
            pairs = [(point_time(p), point_error(p, metric)) for p in usable]
            front = [pairs[i] for i in pareto_front(pairs)]
            ax.step([t for t, _ in front], [e for _, e in front], where="post", color="black", lw=1.0,
                    label="Pareto front", zorder=2)
        floor = _floor_value(noise_floors.get(scene), metric)
        if floor:
            ax.axhline(floor, color="grey", ls="--", lw=0.8, label="reference noise floor")
        ax.set_xscale("log")
        ax.set_yscale("log")
        _plain_log_ticks(ax)
        ax.set_title(scene)
        ax.set_xlabel("frame GPU time (ms, median)")
        ax.set_ylabel(metric)
        ax.grid(True, which="both", lw=0.3, alpha=0.5)
        if not usable:
            ax.text(0.5, 0.5, "no successful points", ha="center", va="center", transform=ax.transAxes)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(by_scene):]:
        ax.set_visible(False)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _floor_value(floor, metric):
    if not floor:
        return None
    part, name = metric.split(".")
    value = (floor.get(part) or {}).get(name)
    if value is None:
        return None
    return 1.0 - value if name == "ssim" else value


def chart_passes(by_scene, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows, cols = _panel_grid(len(by_scene))
    heights = [max(2.0, 0.28 * len(points) + 1.2) for points in by_scene.values()]
    fig, axes = plt.subplots(rows, cols, figsize=(6.5 * cols, max(heights) * rows), squeeze=False)
    palette = __import__("matplotlib").colormaps["tab20"]
    pass_names = []
    for points in by_scene.values():
        for p in points:
            for name in ((p.get("stats") or {}).get("passes") or {}):
                if name not in pass_names:
                    pass_names.append(name)
    colours = {n: palette(i % 20) for i, n in enumerate(pass_names)}
    for ax, (scene, points) in zip(axes.flat, by_scene.items()):
        ok = sorted([p for p in points if p.get("status") == "ok" and point_time(p) is not None], key=point_time)
        labels = [f"{p['method']}: {p['label']}"[:48] for p in ok]
        left = np.zeros(len(ok))
        for name in pass_names:
            widths = np.array([((p["stats"].get("passes") or {}).get(name) or 0.0) for p in ok])
            if widths.any():
                ax.barh(range(len(ok)), widths, left=left, color=colours[name], label=name)
                left += widths
        ax.set_yticks(range(len(ok)))
        ax.set_yticklabels(labels, fontsize=7)
        ax.invert_yaxis()
        ax.set_xlabel("GPU time per pass (ms, median)")
        ax.set_title(scene)
        ax.legend(fontsize=7, loc="lower right")
    for ax in list(axes.flat)[len(by_scene):]:
        ax.set_visible(False)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def _read_png(path):
    from PIL import Image

    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"))


def chart_grid(scene, points, metric, reference_folder, results_folders, path):
    """Rows: reference (display-mapped full, direct, indirect), then each method's best point."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    full = exr.read_rgb(os.path.join(reference_folder, "full.exr"))
    direct = exr.read_rgb(os.path.join(reference_folder, "direct.exr"))
    scale = auto_exposure_scale(full)
    rows = [("reference", [("full", ldr_display(full, scale)), ("direct", ldr_display(direct, scale)),
                           ("indirect", ldr_display(np.maximum(full - direct, 0.0), scale))])]
    usable = _usable(points, metric)
    for method in _methods(usable):
        best = min((p for p in usable if p["method"] == method), key=lambda p: point_error(p, metric))
        folder = os.path.join(results_folders[id(best)], best["folder"])
        cells = [(f"{best['label'][:60]}\n{metric} {point_error(best, metric):.3g}, {point_time(best):.3g} ms",
                  _read_png(os.path.join(folder, "frame.png")))]
        for name, title in (("error_full.png", "HDR-FLIP full"), ("error_indirect.png", "HDR-FLIP indirect")):
            if os.path.isfile(os.path.join(folder, name)):
                cells.append((title, _read_png(os.path.join(folder, name))))
        rows.append((method, cells))
    cols = max(len(c) for _, c in rows)
    fig, axes = plt.subplots(len(rows), cols, figsize=(3.2 * cols, 2.7 * len(rows)), squeeze=False)
    for r, (name, cells) in enumerate(rows):
        for c in range(cols):
            ax = axes[r][c]
            ax.axis("off")
            if c < len(cells):
                ax.imshow(cells[c][1])
                ax.set_title(f"{name}: {cells[c][0]}" if c == 0 else cells[c][0], fontsize=7)
    fig.suptitle(scene)
    fig.tight_layout()
    fig.savefig(path, dpi=90, pil_kwargs={"quality": 85})
    plt.close(fig)


def _fmt(value, digits=4):
    return "-" if value is None else f"{value:.{digits}g}"


def _markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def scene_sections(scene, points, metric, margin, budgets, targets, noise_floor):
    """Markdown for one scene and the numbers behind it."""
    usable = _usable(points, metric)
    lines = [f"### {scene}", ""]
    floor = _floor_value(noise_floor, metric)
    if floor is not None:
        lines += [f"Reference noise floor ({metric}, two seeds): {_fmt(floor)}.", ""]
    point_rows = []
    for p in points:
        point_rows.append([p["method"], p["label"], p["status"] if p["status"] == "ok" else f"failed: {p['message']}",
                           _fmt(point_time(p)), _fmt((p.get("full") or {}).get("hdr_flip")),
                           _fmt((p.get("full") or {}).get("relmse")),
                           _fmt((p.get("indirect") or {}).get("hdr_flip")),
                           _fmt((p.get("indirect") or {}).get("relmse"))])
    lines += [_markdown_table(["method", "setting", "status", "GPU ms", "full HDR-FLIP", "full relMSE",
                               "indirect HDR-FLIP", "indirect relMSE"], point_rows), ""]
    summary = {"points": len(points), "usable": len(usable)}
    if usable:
        scene_budgets = budgets or _quartiles([point_time(p) for p in usable])
        scene_targets = targets or _quartiles([point_error(p, metric) for p in usable])
        et = equal_time(usable, metric, scene_budgets)
        ee = equal_error(usable, metric, scene_targets)
        lines += [f"Equal time: best {metric} within each frame-time budget.", "",
                  _markdown_table(["method"] + [f"<= {b:g} ms" for b in scene_budgets],
                                  [[m] + [_fmt(v) for v in vals] for m, vals in et.items()]), "",
                  f"Equal error: lowest frame time (ms) reaching each {metric} target.", "",
                  _markdown_table(["method"] + [f"<= {t:g}" for t in scene_targets],
                                  [[m] + [_fmt(v) for v in vals] for m, vals in ee.items()]), ""]
        picked = pick_scene(points, metric, margin, 0.0)
        pick = picked["pick"]
        lines += [f"Pick (cheapest within {margin:.0%} of the best {metric} {_fmt(picked['best']['error'])}): "
                  f"**{pick['method']}, {pick['label']}**, {metric} {_fmt(pick['error'])} at "
                  f"{_fmt(pick['frame_gpu_ms'])} ms.", ""]
        for auto in picked["auto"]:
            chose = f"; auto chose {auto['auto_chose']}" if "auto_chose" in auto else ""
            lines += [f"lpv.mode=auto: {metric} {_fmt(auto['error'])} at {_fmt(auto['frame_gpu_ms'])} ms, "
                      f"{'within' if auto['within_margin'] else 'outside'} the margin{chose}.", ""]
        summary.update({"equal_time": {"budgets_ms": scene_budgets, "errors": et},
                        "equal_error": {"targets": scene_targets, "times_ms": ee}, "pick": picked})
    else:
        lines += ["No successful point: nothing to chart.", ""]
    lines += [f"![{scene}](grid_{scene}.jpg)", ""]
    return lines, summary


def run_report(args):
    docs = [load_results(p) for p in args.results]
    budgets = _numbers(args.budgets_ms, "--budgets-ms")
    targets = _numbers(args.targets, "--targets")
    if not math.isfinite(args.margin) or args.margin < 0:
        raise ToolkitError("--margin must be a non-negative number")
    out = args.out or os.path.join(docs[0]["_folder"], "report")
    os.makedirs(out, exist_ok=True)
    by_scene, folders, references, floors = {}, {}, {}, {}
    for doc in docs:
        for p in doc["points"]:
            by_scene.setdefault(p["scene"], []).append(p)
            folders[id(p)] = doc["_folder"]
        references.update(doc.get("sweep", {}).get("references", {}))
        floors.update(doc.get("noise_floor", {}))
    if not by_scene:
        raise ToolkitError(f"{args.results[0]}: the results hold no points")
    colours = method_colours([p["method"] for ps in by_scene.values() for p in ps])
    chart_pareto(by_scene, args.metric, colours, floors, os.path.join(out, "pareto.png"))
    chart_passes(by_scene, os.path.join(out, "passes.png"))
    written = ["pareto.png", "passes.png"]
    lines = [f"# {args.title}", "",
             f"Sweeps: {', '.join(d.get('sweep', {}).get('name', '?') for d in docs)}; error metric {args.metric}; "
             f"renderer {docs[0].get('renderer', {}).get('sha256', '?')[:12]}.", "",
             "![error against frame time](pareto.png)", "", "![per-pass GPU time](passes.png)", ""]
    summaries = {}
    for scene, points in by_scene.items():
        if scene in references:
            chart_grid(scene, points, args.metric, resolve(references[scene]), folders,
                       os.path.join(out, f"grid_{scene}.jpg"))
            written.append(f"grid_{scene}.jpg")
        section, summaries[scene] = scene_sections(scene, points, args.metric, args.margin, budgets, targets,
                                                   floors.get(scene))
        lines += section
    with open(os.path.join(out, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines).rstrip() + "\n")
    written.append("report.md")
    return {"out": out, "metric": args.metric, "files": written, "scenes": summaries}


def format_table(report):
    lines = [f"report in {report['out']} ({report['metric']}): {', '.join(report['files'])}"]
    for scene, s in report["scenes"].items():
        pick = (s.get("pick") or {}).get("pick")
        text = f"pick {pick['method']} {pick['label']} ({pick['error']:.4g} @ {pick['frame_gpu_ms']:.3g} ms)" \
            if pick else "no successful point"
        lines.append(f"{scene:<20}{s['usable']:>3}/{s['points']:<3} points  {text}")
    return "\n".join(lines)
