"""study.html: a study's page, self-contained like report.html (base64 PNG plots by matplotlib).

It shows the objective against each swept value, the distinct optima of the variants with how
many reached each (a multi-start's answer), small multiples of every variant's motion (its
coordinates over time), and the table of study.csv.
"""
import math
import os

from .report import figure, figure_to_png, html_escape, plt
from ._spacetime import read_sto

MAX_SMALL_MULTIPLES = 48

PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>
body {{ font-family: sans-serif; margin: 1.5em; color: #222; }}
table {{ border-collapse: collapse; font-size: 0.85em; }} td, th {{ border: 1px solid #ccc; padding: 2px 6px; }}
.plot img {{ max-width: 100%; }} .fail {{ color: #b00; }} .pass {{ color: #070; }}
</style></head><body>
<h1>{title}</h1>
<p>Setup: {setup}. {count} variants; {succeeded} solved successfully. Folder: {folder}.</p>
<h2>Optima</h2>
<table id="optima"><tr><th>objective</th><th>variants</th></tr>{optima_rows}</table>
<h2>Plots</h2>
{plots}
<h2>Variants</h2>
<table id="variants"><tr>{header}</tr>{rows}</table>
<script>
// What a test in headless chromium reads back: how many plots there are and how many decoded.
window.addEventListener("load", () => {{
  const images = Array.from(document.querySelectorAll("figure.plot img"));
  document.body.dataset.plots = images.length;
  document.body.dataset.plotsLoaded = images.filter((image) => image.complete && image.naturalWidth > 0).length;
}});
</script>
</body></html>
"""


def _numbers(text):
    try:
        return [float(word) for word in str(text).split()]
    except ValueError:
        return None


def swept_axis(texts):
    """The x values of a sweep's value texts and their label suffix: the number itself, or the
    first element that varies when the values are lists, or the value's index otherwise."""
    parsed = [_numbers(t) for t in texts]
    if all(p and len(p) == len(parsed[0]) for p in parsed):
        for k in range(len(parsed[0])):
            if len({p[k] for p in parsed}) > 1:
                return [p[k] for p in parsed], "" if len(parsed[0]) == 1 else f" (element {k + 1})"
        return [p[0] for p in parsed], ""
    return list(range(len(texts))), " (value index)"


def plot_objective_over(rows, path):
    xs, suffix = swept_axis([r[path] for r in rows])
    fig, ax = plt.subplots(figsize=(6, 3.2))
    for success, marker, label in ((True, "o", "solved"), (False, "x", "not solved")):
        points = [(x, float(r["objective"])) for x, r in zip(xs, rows)
                  if (r.get("success") is True) == success and r.get("objective")
                  and math.isfinite(float(r["objective"]))]
        if points:
            ax.plot([p[0] for p in points], [p[1] for p in points], marker, label=label)
    ax.set_xlabel(path + suffix)
    ax.set_ylabel("objective")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    return figure_to_png(fig)


def plot_optima(optima):
    fig, ax = plt.subplots(figsize=(6, 2.8))
    labels = [f"{value:.6g}" for value, _ in optima]
    ax.bar(range(len(optima)), [count for _, count in optima], tick_label=labels)
    ax.set_xlabel("objective of the optimum reached")
    ax.set_ylabel("variants")
    return figure_to_png(fig)


def plot_small_multiples(rows):
    """Each variant's coordinates over time, one small panel per variant."""
    shown = [r for r in rows if os.path.isfile(os.path.join(r["folder"], "solution.sto"))][:MAX_SMALL_MULTIPLES]
    columns = min(6, max(1, len(shown)))
    lines = max(1, math.ceil(len(shown) / columns))
    fig, axes = plt.subplots(lines, columns, figsize=(2.2 * columns, 1.8 * lines), squeeze=False, sharex=True)
    for ax in axes.flat:
        ax.set_visible(False)
    for ax, r in zip(axes.flat, shown):
        solution = read_sto(os.path.join(r["folder"], "solution.sto"))
        for j, label in enumerate(solution.labels):
            if label.endswith("/value"):
                ax.plot(solution.times, solution.column(j), linewidth=0.8)
        ax.set_visible(True)
        objective = float(r["objective"]) if r.get("objective") else math.nan
        ax.set_title(f"{r['variant']}: {objective:.5g}", fontsize=7, color="black" if r.get("success") is True else "red")
        ax.tick_params(labelsize=6)
    fig.suptitle("Motions: coordinates over time (rad, m)", fontsize=9)
    return figure_to_png(fig)


def write_study_report(study_file, root, rows, sweep_paths, optima):
    """Writes root/study.html (atomically); returns its path."""
    e = html_escape
    plots = [figure(f"objective-{k}", plot_objective_over(rows, path), f"Objective against {path}")
             for k, path in enumerate(sweep_paths) if len(rows) > 1]
    if optima:
        plots.append(figure("optima", plot_optima(optima), "Distinct optima and how many variants reached each"))
    if any(os.path.isfile(os.path.join(r["folder"], "solution.sto")) for r in rows):
        plots.append(figure("motions", plot_small_multiples(rows), "The variants' motions"))
    header = ["variant", "start"] + sweep_paths + ["status", "objective", "iterations", "seconds", "verified"]
    body = "".join("<tr>" + "".join(f"<td>{e(r.get(h, ''))}</td>" for h in header) + "</tr>" for r in rows)
    page = PAGE.format(title=e(os.path.splitext(os.path.basename(study_file))[0]), setup=e(study_file),
                       count=len(rows), succeeded=sum(1 for r in rows if r.get("success") is True), folder=e(root),
                       optima_rows="".join(f"<tr><td>{v:.10g}</td><td>{n}</td></tr>" for v, n in optima),
                       plots="\n".join(plots), header="".join(f"<th>{e(h)}</th>" for h in header), rows=body)
    path = os.path.join(root, "study.html")
    temporary = f"{path}.tmp{os.getpid()}"
    with open(temporary, "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(temporary, path)
    return path
