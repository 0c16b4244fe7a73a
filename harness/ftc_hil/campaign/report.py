"""report.html: one static, self-contained page a person reads, plus envelope.png and envelope.md,
verdicts.md and spread.png.

Every figure is embedded (a PNG data URI), so the page needs nothing beside it to show; its
links go to files in the campaign folder (the worst runs' figures and summaries, the tables).
Sections: what ran, the verdicts per controller, the envelope maps and table, how the
results spread over the campaign's values, the worst runs with figures and the one-line
`ftc-hil run` that repeats each, and any run that could not be carried out with the reason.
"""
from __future__ import annotations

import base64
import html
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ftc_hil.campaign import envelope as env
from ftc_hil.campaign.plan import Planner, reproduce_command
from ftc_hil.campaign.spec import Campaign

REPORT_NAME = "report.html"
ENVELOPE_FIGURE = "envelope.png"
ENVELOPE_TABLE = "envelope.md"
VERDICT_TABLE = "verdicts.md"
SPREAD_FIGURE = "spread.png"
WORST_FIGURES = ("angles.png", "errors.png", "deflections.png")
VERDICTS = ("passed", "bounds lost", "aircraft lost", "not carried out")
VERDICT_COLOUR = {"passed": "tab:green", "bounds lost": "tab:orange", "aircraft lost": "tab:red",
                  "not carried out": "0.6"}
MAX_SPREAD_PANELS = 12


@dataclass(frozen=True)
class ReportInput:
    campaign: Campaign
    planner: Planner
    rows: list[dict[str, Any]]
    searches: list[env.RaySearch]
    worst: list[dict[str, Any]]
    out_dir: Path
    engine: str
    wall_time_s: float
    flown: int
    version: str


def verdict(row: dict[str, Any]) -> str:
    if row["status"] == "not_run":
        return "not carried out"
    if row["passed"]:
        return "passed"
    return "bounds lost" if row["survived"] else "aircraft lost"


def _fmt(x: Any, digits: int = 3) -> str:
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.{digits}g}" if math.isfinite(x) else str(x)
    return str(x)


def _png(fig: Any) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    return buf.getvalue()


def _img(data: bytes, alt: str) -> str:
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{base64.b64encode(data).decode()}">'


def _facts(pairs: list[tuple[str, str]]) -> str:
    rows = "".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(v)}</td></tr>" for k, v in pairs)
    return f"<table>{rows}</table>"


def _table(header: list[str], body: list[list[str]]) -> str:
    cell = html.escape
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    rows = "".join("<tr>" + "".join(f"<td>{cell(c)}</td>" for c in r) + "</tr>" for r in body)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>"


# ---------------------------------------------------------------- verdicts

def _counts(rows: list[dict[str, Any]], controllers: tuple[str, ...]) -> dict[str, dict[str, int]]:
    out = {c: {v: 0 for v in VERDICTS} for c in controllers}
    for r in rows:
        out[r["controller"]][verdict(r)] += 1
    return out


def _verdict_figure(counts: dict[str, dict[str, int]]) -> bytes:
    fig, ax = plt.subplots(figsize=(6.5, 0.6 + 0.5 * len(counts)))
    names = list(counts)
    left = [0] * len(names)
    for v in VERDICTS:
        widths = [counts[c][v] for c in names]
        ax.barh(names, widths, left=left, color=VERDICT_COLOUR[v], label=v)
        left = [a + b for a, b in zip(left, widths, strict=True)]
    ax.invert_yaxis()
    ax.set_xlabel("runs")
    ax.legend(ncol=4, fontsize=7, loc="lower center", bbox_to_anchor=(0.5, 1.0), frameon=False)
    fig.tight_layout()
    return _png(fig)


VERDICT_HEADER = ["controller", "runs", *VERDICTS, "median worst bound ratio"]


def _verdict_rows(rows: list[dict[str, Any]], counts: dict[str, dict[str, int]]) -> list[list[str]]:
    body = []
    for c, n in counts.items():
        ratios = sorted(r["worst_bound_ratio"] for r in rows if r["controller"] == c and r["status"] != "not_run")
        median = ratios[len(ratios) // 2] if ratios else None
        body.append([c, str(sum(n.values())), *[str(n[v]) for v in VERDICTS], _fmt(median)])
    return body


def _markdown(header: list[str], body: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(c or "-" for c in r) + " |" for r in body]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------- envelopes

def _groups(searches: list[env.RaySearch]) -> dict[tuple[int, str, str, str], list[env.RaySearch]]:
    out: dict[tuple[int, str, str, str], list[env.RaySearch]] = {}
    for s in searches:
        out.setdefault((s.sid.envelope, s.sid.fault_type, s.sid.surface, s.sid.controller), []).append(s)
    return out


def _envelope_axes(ax: Any, rays: list[env.RaySearch]) -> None:
    spec = rays[0].spec
    sx, sy = spec.max_loss, spec.bias_sign * spec.max_bias_deg
    for survive, colour, alpha, lw in ((True, "tab:orange", 0.25, 3.0), (False, "tab:green", 0.45, 2.0)):
        pts = env.polygon(rays, survive)
        xs, ys = [x * sx for x, _ in pts], [y * sy for _, y in pts]
        ax.fill(xs, ys, color=colour, alpha=alpha, lw=0)
        # The outline too: a region that is only a line along an axis still shows.
        ax.plot(xs + xs[:1], ys + ys[:1], color=colour, lw=lw, alpha=min(1.0, 2 * alpha), solid_capstyle="round")
    marks = {(True, True): ("o", "tab:green"), (False, True): ("^", "tab:orange"), (False, False): ("x", "tab:red")}
    for r in rays:
        for s, res in r.results.items():
            x, y = r.unit_point(s)
            m, c = marks.get(res, ("s", "0.5")) if res is not None else ("s", "0.5")
            ax.plot(x * sx, y * sy, m, color=c, ms=3.5)
    ax.set_xlim(-0.04 * sx, sx * 1.04)
    ax.set_ylim(*sorted((-0.04 * sy, sy * 1.04)))
    ax.grid(True, lw=0.3)


def envelope_figure(searches: list[env.RaySearch], index: int) -> bytes | None:
    """One panel per surface (rows) and controller (columns): held (green), survived (orange)."""
    sized = [s for s in searches if s.sid.envelope == index and s.sized]
    if not sized:
        return None
    surfaces = list(dict.fromkeys(s.sid.surface for s in sized))
    controllers = list(dict.fromkeys(s.sid.controller for s in sized))
    fig, axs = plt.subplots(len(surfaces), len(controllers), figsize=(2.6 * len(controllers) + 0.6,
                                                                      2.2 * len(surfaces) + 0.6),
                            squeeze=False, sharex=True, sharey=True)
    groups = _groups(sized)
    for i, surf in enumerate(surfaces):
        for j, ctrl in enumerate(controllers):
            ax = axs[i][j]
            _envelope_axes(ax, groups[(index, "wrong", surf, ctrl)])
            if i == 0:
                ax.set_title(ctrl, fontsize=9)
            if j == 0:
                ax.set_ylabel(f"{surf}\nbias (deg)", fontsize=8)
            if i == len(surfaces) - 1:
                ax.set_xlabel("loss of effectiveness", fontsize=8)
            ax.tick_params(labelsize=7)

    handles = [Patch(color="tab:green", alpha=0.6, label="bounds hold"),
               Patch(color="tab:orange", alpha=0.35, label="survives"),
               Line2D([], [], ls="", marker="o", color="tab:green", label="run passed"),
               Line2D([], [], ls="", marker="^", color="tab:orange", label="bounds lost"),
               Line2D([], [], ls="", marker="x", color="tab:red", label="aircraft lost")]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=7, frameon=False)
    fig.tight_layout(rect=(0.0, 0.1 if len(surfaces) == 1 else 0.06, 1.0, 1.0))
    return _png(fig)


def _edge(b: env.Boundary, scale: float, unit: str) -> str:
    text = f"{b.value * scale:.3g}{unit}"
    return f">= {text}" if b.value >= 1.0 else text


def _together(r: env.RaySearch, b: env.Boundary) -> str:
    """The boundary on a ray between the axes, as its (loss, bias) point."""
    loss_u, bias_u = r.unit_point(b.value)
    text = f"{loss_u * r.spec.max_loss:.2g} and {bias_u * r.spec.max_bias_deg:.2g} deg"
    return f">= {text}" if b.value >= 1.0 else text


def envelope_rows(searches: list[env.RaySearch]) -> list[list[str]]:
    """One row per envelope, fault type, surface and controller: for the bounds holding and for
    surviving, the boundary along loss alone, along the ray nearest 45 deg, and along bias alone."""
    rows = []
    for (_, ftype, surf, ctrl), rays in _groups(searches).items():
        rays = sorted(rays, key=lambda r: r.sid.ray)
        if not rays[0].sized:
            res = rays[0].results.get(1.0)
            held = "-" if res is None else ("yes" if res[0] else "no")
            lived = "-" if res is None else ("yes" if res[1] else "no")
            rows.append([surf, ftype, ctrl, held, "", "", lived, "", ""])
            continue
        spec = rays[0].spec
        first, last = rays[0], rays[-1]
        middle = min(rays, key=lambda r: abs(r.angle_rad - math.pi / 4))
        row = [surf, ftype, ctrl]
        for survive in (False, True):
            def pick(r: env.RaySearch, survive: bool = survive) -> env.Boundary:
                return r.survive if survive else r.hold
            row += [_edge(pick(first), spec.max_loss, ""), _together(middle, pick(middle)),
                    _edge(pick(last), spec.max_bias_deg, " deg")]
        odd = sum(r.non_monotone(False) + r.non_monotone(True) for r in rays)
        if odd:
            row[-1] += f" ({odd} runs off the monotone picture)"
        rows.append(row)
    return rows


ENVELOPE_HEADER = ["surface", "fault", "controller", "holds: loss alone", "holds: loss and bias",
                   "holds: bias alone", "survives: loss alone", "survives: loss and bias", "survives: bias alone"]


def envelope_markdown(searches: list[env.RaySearch]) -> str:
    return _markdown(ENVELOPE_HEADER, envelope_rows(searches))


# ---------------------------------------------------------------- spread over the campaign's values

def _numeric_values(rows: list[dict[str, Any]]) -> dict[str, list[tuple[float, float, str]]]:
    out: dict[str, list[tuple[float, float, str]]] = {}
    for r in rows:
        if r["group"] != "grid" or r["status"] == "not_run":
            continue
        for k, v in json.loads(r["values_json"]).items():
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                out.setdefault(k, []).append((float(v), r["worst_bound_ratio"], r["controller"]))
    return {k: v for k, v in out.items() if len({x for x, _, _ in v}) > 1}


def spread_figure(rows: list[dict[str, Any]], controllers: tuple[str, ...]) -> bytes | None:
    """Worst bound ratio against each value the campaign varied, per controller."""
    values = _numeric_values(rows)
    if not values:
        return None
    keys = list(values)[:MAX_SPREAD_PANELS]
    ncol = min(3, len(keys))
    nrow = math.ceil(len(keys) / ncol)
    fig, axs = plt.subplots(nrow, ncol, figsize=(3.3 * ncol, 2.4 * nrow), squeeze=False)
    for ax in axs.flat[len(keys):]:
        ax.set_visible(False)
    for ax, key in zip(axs.flat, keys, strict=False):
        for c in controllers:
            pts = [(x, min(y, 1e3)) for x, y, cc in values[key] if cc == c]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], ".", ms=3, label=c)
        ax.axhline(1.0, color="k", lw=0.6, ls="--")
        ax.set_yscale("log")
        ax.set_title(key, fontsize=8)
        ax.tick_params(labelsize=7)
    axs.flat[0].set_ylabel("worst |error| / bound", fontsize=8)
    axs.flat[0].legend(fontsize=6)
    fig.tight_layout()
    return _png(fig)


# ---------------------------------------------------------------- worst runs and the rest

def _values_text(row: dict[str, Any]) -> str:
    values = json.loads(row["values_json"])
    return ", ".join(f"{k} = {json.dumps(v)}" for k, v in values.items()) or "(base scenario)"


def _worst_section(data: ReportInput) -> str:
    parts = []
    for rank, row in enumerate(data.worst, 1):
        folder = data.out_dir / "worst" / row["key"]
        command = reproduce_command(Path(row["scenario"]), row["controller"], tuple(row["overrides"]))
        failed = ", ".join(row["failed_criteria"] or []) or "none"
        exit_ = f"{row['first_exit_axis']} at {row['first_exit_s']:.2f} s" if row["first_exit_axis"] else "-"
        figs = []
        for name in WORST_FIGURES:
            f = folder / name
            if f.is_file():
                figs.append(f'<a href="worst/{row["key"]}/{name}">{_img(f.read_bytes(), name)}</a>')
        links = (f'<a href="worst/{row["key"]}/summary.json">summary.json</a>'
                 if (folder / "summary.json").is_file() else "figures not made (the re-run was not carried out)")
        parts.append(
            f'<section class="run" id="worst-{rank}"><h3>{rank}. {html.escape(row["controller"])}: '
            f'{html.escape(verdict(row))}, worst bound ratio {_fmt(row["worst_bound_ratio"])}</h3>'
            f"<p>{html.escape(_values_text(row))}</p>"
            f"<p>first exit: {html.escape(exit_)}; failed criteria: {html.escape(failed)}; "
            f"end: {html.escape(str(row['end_reason']))}; {links}</p>"
            f"<pre>{html.escape(command)}</pre><div class=\"figs\">{''.join(figs)}</div></section>")
    return "".join(parts) or "<p>No run to show.</p>"


def _not_run_section(rows: list[dict[str, Any]]) -> str:
    bad = [r for r in rows if r["status"] == "not_run"]
    if not bad:
        return "<p>Every run was carried out.</p>"
    return _table(["controller", "values", "attempts", "reason"],
                  [[r["controller"], _values_text(r), str(r["attempts"]), r["reason"] or ""] for r in bad])


CSS = """body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;font-size:13px;margin:.5em 0}td,th{border:1px solid #bbb;padding:2px 6px}
th{background:#eee}pre{background:#f4f4f4;padding:6px;white-space:pre-wrap;word-break:break-all}
img{max-width:100%}.figs img{width:32%;margin-right:1%}h3{margin-bottom:.2em}"""


def write(data: ReportInput) -> Path:
    """report.html, verdicts.md (and envelope.png, envelope.md when the campaign has envelopes, spread.png
    when it varies a number); its path."""
    c = data.campaign
    counts = _counts(data.rows, c.controllers)
    total = len(data.rows)
    rate = data.flown / data.wall_time_s * 60.0 if data.wall_time_s > 0 else 0.0
    body = [f"<h1>Campaign {html.escape(c.name)}</h1><p>{html.escape(c.description)}</p>",
            _facts([("base scenario", data.planner.scenario_ref), ("fixed --set", " ".join(c.overrides) or "-"),
                    ("controllers", ", ".join(c.controllers)),
                    ("runs", f"{total} ({data.flown} flown in this invocation)"), ("engine", data.engine),
                    ("wall time", f"{data.wall_time_s:.0f} s ({rate:.0f} runs per minute flown)"),
                    ("code version", data.version), ("ftppc_sitl build (sha256)", data.planner.build_hash)]),
            ('<p><a href="#verdicts">verdicts</a> | <a href="#envelopes">envelopes</a> | '
             '<a href="#spread">spread</a> | <a href="#worst">worst runs</a> | '
             '<a href="#not-run">not carried out</a></p>'),
            '<h2 id="verdicts">Verdicts</h2>',
            ("<p>passed: every criterion held; bounds lost: a prescribed bound was left but the aircraft "
             "flew on; aircraft lost: a crash, stall, dive, divergence or an unfinished run "
             f'(<a href="{VERDICT_TABLE}">{VERDICT_TABLE}</a>).</p>'),
            _table(VERDICT_HEADER, _verdict_rows(data.rows, counts)),
            _img(_verdict_figure(counts), "verdicts per controller"),
            '<h2 id="envelopes">Envelopes</h2>']
    envelope_md = envelope_markdown(data.searches) if data.searches else ""
    if data.searches:
        body.append("<p>Largest fault (one surface at a time) for which the bounds hold, and for which the "
                    "aircraft survives, found by bisection along rays of the (loss of effectiveness, bias) "
                    f'plane (<a href="{ENVELOPE_TABLE}">{ENVELOPE_TABLE}</a>).</p>')
        body.append(_table(ENVELOPE_HEADER, envelope_rows(data.searches)))
        for i in range(len(c.envelopes)):
            fig = envelope_figure(data.searches, i)
            if fig is not None:
                name = ENVELOPE_FIGURE if i == 0 else f"envelope_{i}.png"
                (data.out_dir / name).write_bytes(fig)
                body.append(f'<p><a href="{name}">{_img(fig, f"envelope {i}")}</a></p>')
        (data.out_dir / ENVELOPE_TABLE).write_text(envelope_md)
    else:
        body.append("<p>This campaign has no envelope search.</p>")
    body.append('<h2 id="spread">Spread over the campaign\'s values</h2>')
    spread = spread_figure(data.rows, c.controllers)
    if spread is not None:
        (data.out_dir / SPREAD_FIGURE).write_bytes(spread)
        body.append(f'<p><a href="{SPREAD_FIGURE}">{_img(spread, "worst bound ratio per value")}</a></p>')
    else:
        body.append("<p>No numeric value was varied.</p>")
    body += ['<h2 id="worst">Worst runs</h2>', _worst_section(data),
             '<h2 id="not-run">Not carried out</h2>', _not_run_section(data.rows)]
    (data.out_dir / VERDICT_TABLE).write_text(_markdown(VERDICT_HEADER, _verdict_rows(data.rows, counts)))
    page = (f"<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>campaign {html.escape(c.name)}</title>"
            f"<style>{CSS}</style></head><body>{''.join(body)}</body></html>\n")
    out = data.out_dir / REPORT_NAME
    tmp = out.with_suffix(".html.tmp")
    tmp.write_text(page, encoding="utf-8")
    tmp.replace(out)
    return out
