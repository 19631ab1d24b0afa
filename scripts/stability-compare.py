#!/usr/bin/env python3
"""The stability study of SI_L and PV_L (Luo 2008 Fig. 7), made decisive (issue 21 item 5).

Reads the per-point CSVs written by `runsafe derive` (one row per motion and T_eq: the limit
magnification k, SI and PV of the crest at k = 1, SI_L, PV_L, status) for several cases (vehicle x
criterion) and writes, per case and per PV definition (absolute crest velocity, structure's relative
velocity):

  * the mean over T_eq of the CoV of SI_L and PV_L (sample CoV, n - 1, as `runsafe derive`), and
    the ratio PV/SI of those means;
  * percentile bootstrap confidence intervals of each mean CoV and of the ratio (resampling unit:
    the motion, drawn with replacement, the same draw for every T_eq and both indices; count and
    seed given on the command line and printed in the report);
  * the per-T_eq ordering: at how many T_eq the SI_L CoV is below the PV_L CoV, and at how many the
    bootstrap says so with 95 % (or the reverse);
  * a Markdown report and an SVG figure of the CoV per T_eq.

Nothing of the derivation is recomputed: SI_L, PV_L, k come from the CSVs. Only for a case without
its own relative-velocity derivation is PV_L(relative) composed as k x PV_rel(crest), with PV_rel of
the crest from a relative-velocity derivation of the same motion set and grid (the crest does not
depend on the vehicle; the script checks that both CSVs have the same SI of the crest at every point).

  scripts/stability-compare.py --out docs/derived/stability-study \\
      --case rigid-rocking "wheel lift 25 mm" docs/derived/rtri-2006-si-envelope.csv \\
      --case-relative rigid-rocking docs/derived/rtri-2006-pv-relative.csv \\
      --case-report rigid-rocking docs/derived/rtri-2006-si-envelope-report.md \\
      --relative-crest docs/derived/rtri-2006-pv-relative.csv ...

The full study command is recorded in scripts/stability-study.sh (and in the report it writes).
"""
import argparse
import csv
import hashlib
import math
import os
import random
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
from runsafe_figure import default_runsafe, write_figure  # noqa: E402  (scripts/lib/)

PAPER_SI, PAPER_PV = "about 0.1", "about 0.3 to 0.5"


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def vehicle_model(path):
    """The vehicle model ("multibody 1.1.0") recorded in the basis of the derivation that wrote
    PATH (its edition YAML beside it or in provisions/), or None."""
    stem = os.path.basename(path)
    for suffix in ("-report.md", ".csv"):
        if stem.endswith(suffix):
            stem = stem[: -len(suffix)]
    here = os.path.dirname(path)
    for y in (os.path.join(here, stem + ".yaml"),
              os.path.join(here, "..", "..", "provisions", stem + ".yaml")):
        if os.path.isfile(y):
            with open(y, encoding="utf-8") as f:
                for line in f:
                    t = line.strip()
                    if t.startswith("vehicle: "):
                        return t[len("vehicle: "):].strip('"')
    return None


def read_points(path):
    """{(motion, teq): row} and the motion order, from a `runsafe derive --csv` file."""
    pts, motions, teqs = {}, [], []
    with open(path, newline="", encoding="utf-8") as f:
        rd = csv.DictReader(f)
        need = {"motion", "teq_s", "k", "si_crest", "pv_crest_cm_s", "si_limit", "pv_limit_cm_s", "status"}
        if not need.issubset(rd.fieldnames or []):
            sys.exit(f"{path}: not a `runsafe derive` CSV (columns {sorted(need)} expected)")
        for r in rd:
            m, t = r["motion"], float(r["teq_s"])
            if m not in motions:
                motions.append(m)
            if t not in teqs:
                teqs.append(t)
            pts[(m, t)] = dict(k=float(r["k"]), si_crest=float(r["si_crest"]), pv_crest=float(r["pv_crest_cm_s"]),
                               si=float(r["si_limit"]), pv=float(r["pv_limit_cm_s"]), ok=r["status"] != "no-limit",
                               status=r["status"], governing=r.get("governing", ""))
    if len(pts) != len(motions) * len(teqs):
        sys.exit(f"{path}: {len(pts)} points for {len(motions)} motions x {len(teqs)} T_eq")
    return pts, motions, sorted(teqs)


def same_crest(a, b, what):
    """Both CSVs must describe the same crest responses (same motions, normalisation, grid)."""
    if set(a) != set(b):
        sys.exit(f"{what}: the two CSVs have different (motion, T_eq) points")
    for key in a:
        if a[key]["si_crest"] != b[key]["si_crest"]:
            sys.exit(f"{what}: SI of the crest differs at {key}: {a[key]['si_crest']} vs {b[key]['si_crest']} "
                     "(another motion set, normalisation or SI definition)")


def cov(values):
    n = len(values)
    if n < 2:
        return None
    m = sum(values) / n
    if m == 0:
        return None
    return math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)) / m


def covs(series, motions, teqs, draw):
    """CoV per T_eq over the drawn motions (points with a limit only; None below 2 points)."""
    out = []
    for t in teqs:
        vals = [series[(motions[i], t)] for i in draw if series[(motions[i], t)] is not None]
        out.append(cov(vals))
    return out


def mean_defined(xs):
    v = [x for x in xs if x is not None]
    return sum(v) / len(v) if v else None


def percentile(sorted_xs, q):
    """Linear interpolation between order statistics (numpy's default)."""
    if not sorted_xs:
        return float("nan")
    pos = q * (len(sorted_xs) - 1)
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(sorted_xs) - 1)
    return sorted_xs[lo] + (sorted_xs[hi] - sorted_xs[lo]) * (pos - lo)


class Case:
    def __init__(self, name, criterion, csv_path):
        self.name, self.criterion, self.csv = name, criterion, csv_path
        self.pts, self.motions, self.teqs = read_points(csv_path)
        self.rel_csv = None  # its own relative-velocity derivation, if any
        self.rel_composed_from = None
        self.report = None
        ok = lambda p, v: v if p["ok"] else None
        self.series = {"SI": {k: ok(p, p["si"]) for k, p in self.pts.items()},
                       "PV abs": {k: ok(p, p["pv"]) for k, p in self.pts.items()}}

    def set_relative(self, rel_path, own):
        rel, motions, teqs = read_points(rel_path)
        same_crest(self.pts, rel, f"case {self.name}: {rel_path}")
        if own:
            # the relative derivation ran the same vehicle on the same inputs: the same k at every point
            for key, p in self.pts.items():
                if rel[key]["k"] != p["k"] or rel[key]["ok"] != p["ok"]:
                    sys.exit(f"case {self.name}: {rel_path} has k = {rel[key]['k']} at {key}, {self.csv} k = {p['k']}"
                             " (not the same vehicle and criterion)")
            self.rel_csv = rel_path
            self.series["PV rel"] = {k: (r["pv"] if r["ok"] else None) for k, r in rel.items()}
        else:
            self.rel_composed_from = rel_path
            # k (6 significant digits) x PV_rel of the crest (6 digits): rounding ~1e-6, far below 1e-3
            self.series["PV rel"] = {k: (p["k"] * rel[k]["pv_crest"] if p["ok"] else None) for k, p in self.pts.items()}


def check_report(case):
    """The mean CoVs recomputed from the CSV must be the derivation report's (to its 3 decimals)."""
    with open(case.report, encoding="utf-8") as f:
        text = f.read()
    m = re.search(r"Mean coefficient of variation: SI_L ([0-9.]+), PV_L ([0-9.]+)", text)
    if not m:
        sys.exit(f"{case.report}: no 'Mean coefficient of variation' line")
    draw = list(range(len(case.motions)))
    si = mean_defined(covs(case.series["SI"], case.motions, case.teqs, draw))
    pv = mean_defined(covs(case.series["PV abs"], case.motions, case.teqs, draw))
    if f"{si:.3f}" != m.group(1) or f"{pv:.3f}" != m.group(2):
        sys.exit(f"case {case.name}: mean CoV from {case.csv} is SI {si:.3f} / PV {pv:.3f}, "
                 f"{case.report} says {m.group(1)} / {m.group(2)}")
    return m.group(1), m.group(2)


def analyse(case, n_boot, seed):
    """Point estimates, bootstrap intervals and per-T_eq ordering of one case."""
    M, teqs = len(case.motions), case.teqs
    full = list(range(M))
    defs = [d for d in ("PV abs", "PV rel") if d in case.series]
    point = {s: covs(case.series[s], case.motions, teqs, full) for s in ["SI"] + defs}
    res = {"point": point, "mean": {s: mean_defined(point[s]) for s in point}, "defs": defs}
    rng = random.Random(seed)
    boot = {s: [] for s in point}
    ratio = {d: [] for d in defs}
    below = {d: [0] * len(teqs) for d in defs}  # draws in which CoV SI < CoV PV at T_eq j
    counted = {d: [0] * len(teqs) for d in defs}
    for _ in range(n_boot):
        draw = [rng.randrange(M) for _ in range(M)]
        c = {s: covs(case.series[s], case.motions, teqs, draw) for s in point}
        mn = {s: mean_defined(c[s]) for s in c}
        for s in c:
            if mn[s] is not None:
                boot[s].append(mn[s])
        for d in defs:
            if mn["SI"] and mn[d] is not None:
                ratio[d].append(mn[d] / mn["SI"])
            for j in range(len(teqs)):
                if c["SI"][j] is not None and c[d][j] is not None:
                    counted[d][j] += 1
                    below[d][j] += c["SI"][j] < c[d][j]
    ci = lambda xs: (percentile(sorted(xs), 0.025), percentile(sorted(xs), 0.975), len(xs))
    res["ci"] = {s: ci(boot[s]) for s in boot}
    res["ratio"] = {d: res["mean"][d] / res["mean"]["SI"] for d in defs}
    res["ratio_ci"] = {d: ci(ratio[d]) for d in defs}
    res["p_below"] = {d: [below[d][j] / counted[d][j] if counted[d][j] else None for j in range(len(teqs))]
                      for d in defs}
    # leave-one-out: the motion whose removal moves each mean CoV most, and the mean without it
    res["loo"] = {}
    for srs in point:
        best = None
        for m in range(M):
            v = mean_defined(covs(case.series[srs], case.motions, teqs, [i for i in full if i != m]))
            if v is not None and (best is None or abs(v - res["mean"][srs]) > abs(best[1] - res["mean"][srs])):
                best = (case.motions[m], v)
        res["loo"][srs] = best
    return res


def verdict(r, d):
    lo, hi, _ = r["ratio_ci"][d]
    if lo > 1:
        return "SI_L more stable (the interval of the ratio lies above 1)"
    if hi < 1:
        return "**PV_L more stable** (the interval of the ratio lies below 1)"
    return "not decided by this motion set (the interval of the ratio contains 1)"


def fmt_ci(v, c, digits=3):
    return f"{v:.{digits}f} [{c[0]:.{digits}f}, {c[1]:.{digits}f}]"


DEF_NAMES = {"PV abs": "absolute crest velocity", "PV rel": "structure's relative velocity"}


def write_report(a, cases, results, out):
    outdir = os.path.dirname(os.path.abspath(out)) or "."
    rel = lambda p: os.path.relpath(p, outdir)
    md = ["# Stability of SI_L and PV_L (Luo 2008 Fig. 7): vehicles, criteria and PV definitions", ""]
    md.append("Generated by `scripts/stability-compare.py` from per-point derivation CSVs written by "
              "`runsafe derive` (the regeneration of every input and of this file is `scripts/stability-study.sh`).")
    md.append("These are this engine's numbers with its vehicle models and its stand-in motion set, not the paper's.")
    md.append("")
    md.append(f"Command: `{a.command_line}`")
    md.append("")
    md.append("Inputs:")
    md.append("")
    seen, models = [], set()
    for c in cases:
        for p in [c.csv, c.rel_csv, c.rel_composed_from, c.report]:
            if p and p not in seen:
                seen.append(p)
                model = vehicle_model(p)
                if model:
                    models.add(model)
                md.append(f"- `{rel(p)}` (sha256 {sha256(p)[:16]})" + (f"; vehicle model {model}" if model else ""))
    md.append("")
    # The version decides, not the car: "multibody 1.1.0 (shinkansen-200-type)" is multibody 1.1.0.
    if len({m.split(" (")[0] for m in models if m.startswith("multibody")}) > 1:
        md.append("**The inputs were derived with different versions of the multibody model**: multibody 1.0.0 has "
                  "a vertical flange wall, 1.1.0 the finite-angle flange on which a wheel can climb "
                  "(docs/vehicle-models.md); the shipped multibody editions moved by at most about 3 % between them. "
                  "Cases on 1.0.0 inputs are to be read with that in mind; `scripts/stability-study.sh --rederive` "
                  "brings every input to the current model.")
        md.append("")
    md.append("## Two PV definitions, and the paper's text behind each")
    md.append("")
    md.append("The paper (Luo 2008) defines PV_L in one sentence (§3.3): *\"the values were obtained by multiplying the "
              "safety limit magnifications shown in Fig.5 (a) with the structure velocity response waves calculated "
              "by inputting the normalized seismic motions.\"* It does not say whether that velocity is absolute or "
              "relative to the ground. Both readings are shipped, each as a recorded response option "
              "(`response.pv_velocity` in the edition, `runsafe derive --pv-velocity`) and as its own edition:")
    md.append("")
    md.append("| PV definition | reading of the paper | editions |")
    md.append("|---|---|---|")
    md.append("| **absolute**: peak of the crest's absolute velocity u̇ + v_g | §2.2: *\"PV is a time-domain index "
              "reflecting the intensity (peak velocity) acting on the vehicle\"*; what acts on the vehicle is the "
              "crest's absolute motion (§3.1: the crest's absolute acceleration, integrated, is \"the acting motion\" "
              "of the vehicle simulation), and SI is computed from the same absolute crest acceleration | "
              "`rtri-2006-pv-alternative`, `rtri-2006-pv-alternative-multibody`, `rtri-2006-pv-alternative-japanese-type` |")
    md.append("| **relative**: peak of the structure's velocity response u̇ relative to the ground | §3.3: "
              "*\"structure velocity response waves calculated by inputting the normalized seismic motions\"*: the "
              "response of an SDOF to an input ground motion is, in design practice, its relative response (§2.1: "
              "*\"structural response displacement obtained in seismic design is generally relative\"*) | "
              "`rtri-2006-pv-relative`, `rtri-2006-pv-relative-multibody`, `rtri-2006-pv-relative-japanese-type` |")
    md.append("")
    md.append("The SI definition is the same in every case (SI of the crest's absolute acceleration, 5 % PSV, "
              "0.1-2.5 s, divided by 2.4).")
    md.append("")
    md.append("## Criteria")
    md.append("")
    md.append("The paper's Fig. 7 uses the vertical wheel/rail displacement (wheel lift) of **25 mm** (§3.3); its Fig. 5 "
              "limits use the lateral wheel/rail displacement of **70 mm** (§3.2). Every case below names its "
              "criterion. The rigid-rocking block has no lateral wheel/rail displacement (it pivots on the rail), so "
              "it has the lift case only.")
    md.append("")
    md.append("## Bootstrap")
    md.append("")
    M = {c.name: len(c.motions) for c in cases}
    md.append(f"Percentile intervals (2.5 % and 97.5 %) from **{a.bootstrap} resamples** per case, seed **{a.seed}** "
              "(Python `random.Random(seed)`, the same seed for every case). **Resampling unit: the motion**: a "
              f"resample draws {', '.join(f'{v}' for v in sorted(set(M.values())))} motions with replacement from the "
              "case's motion set and keeps each drawn motion's whole row over T_eq, so SI_L and PV_L (both "
              "definitions) are resampled together and the ratio's interval is paired. A motion drawn twice "
              "counts twice. The interval describes how much the answer depends on *which* motions were chosen, "
              "the variability the paper's 11 records also carry; it does not cover the vehicle model or the "
              "stand-in records (see the sensitivity study). With 11 motions the bootstrap CoV is biased low "
              "(duplicates shrink the spread), so the intervals sit slightly below the point values; the ratio is "
              "much less affected.")
    md.append("")
    md.append("## Results")
    md.append("")
    md.append("| case | criterion | PV definition | mean CoV SI_L [95 % CI] | mean CoV PV_L [95 % CI] | PV/SI [95 % CI] "
              "| T_eq with CoV SI < PV | SI surely lower / PV surely lower (bootstrap ≥ 95 %) | verdict |")
    md.append("|---|---|---|---|---|---|---|---|---|")
    for c in cases:
        r = results[c.name]
        for d in r["defs"]:
            n_t = sum(1 for j in range(len(c.teqs)) if r["point"]["SI"][j] is not None and r["point"][d][j] is not None)
            lower = sum(1 for j in range(len(c.teqs)) if r["point"]["SI"][j] is not None and r["point"][d][j] is not None
                        and r["point"]["SI"][j] < r["point"][d][j])
            pb = r["p_below"][d]
            sure_si = sum(1 for p in pb if p is not None and p >= 0.95)
            sure_pv = sum(1 for p in pb if p is not None and p <= 0.05)
            how = "" if d == "PV abs" or c.rel_csv else " (k x PV_rel of the crest)"
            md.append(f"| {c.name} | {c.criterion} | {DEF_NAMES[d]}{how} | {fmt_ci(r['mean']['SI'], r['ci']['SI'])} "
                      f"| {fmt_ci(r['mean'][d], r['ci'][d])} | {fmt_ci(r['ratio'][d], r['ratio_ci'][d], 2)} "
                      f"| {lower} of {n_t} | {sure_si} / {sure_pv} | {verdict(r, d)} |")
    md.append(f"| Luo 2008 (58-DOF car, its 11 records) | wheel lift 25 mm | not stated | {PAPER_SI} | {PAPER_PV} "
              "| about 3 to 5 | - | - | SI_L more stable |")
    md.append("")
    md.append("**The motion that matters most** (leave-one-out: the motion whose removal moves the mean CoV most, "
              "and the mean CoV without it). A skewed bootstrap interval (the point value near its top) means one "
              "or two motions carry the CoV:")
    md.append("")
    md.append("| case | SI_L | " + " | ".join(f"PV_L {DEF_NAMES[d]}" for d in ("PV abs", "PV rel")) + " |")
    md.append("|---|---|---|---|")
    for c in cases:
        r = results[c.name]
        cell = lambda srs: (f"{r['loo'][srs][0]}: {r['mean'][srs]:.3f} → {r['loo'][srs][1]:.3f}"
                            if srs in r["loo"] and r["loo"][srs] else "-")
        md.append(f"| {c.name} | {cell('SI')} | {cell('PV abs')} | {cell('PV rel')} |")
    md.append("")
    md.append("Reading the table: a verdict is *decided* only when the ratio's whole interval is on one side of 1. "
              "\"T_eq with CoV SI < PV\" counts the point estimates; the next column counts the T_eq where at least "
              "95 % of the resamples put SI_L's CoV below PV_L's (or at most 5 %, PV_L's below SI_L's). "
              "Where a case's relative-velocity PV_L has no derivation of its own it is composed as k x PV_rel of the "
              "crest (marked); where it has one (the shipped relative editions), the script checks that its k "
              "equals the absolute derivation's at every point.")
    md.append("")
    for c in cases:
        if c.report:
            md.append(f"- {c.name}: the mean CoVs recomputed from `{rel(c.csv)}` equal those of `{rel(c.report)}` "
                      f"(SI_L {c.report_cov[0]}, PV_L {c.report_cov[1]}).")
        nm = sum(1 for p in c.pts.values() if p["status"] == "non-monotonic")
        nl = sum(1 for p in c.pts.values() if not p["ok"])
        md.append(f"- {c.name}: {nm} of {len(c.pts)} limit searches non-monotonic (the ratio fell again between "
                  f"magnifications; the limit is the smallest magnification found), {nl} without a limit "
                  "(left out of the CoV at their T_eq).")
    md.append("")
    md.append("**The paper's outlier** (§3.4): *\"the limit values corresponding to seismic motion Kushiro-oki-EW are "
              "extremely high\"*, a record whose short-period components dominate. The stand-in for Kushiro-oki EW is "
              "`chinohills-brea-090` (a small event whose spectrum peaks at 0.2-0.3 s, motion_sets/paper11.yaml). Median "
              "over T_eq of each motion's PV_L, the highest and its ratio to the second highest:")
    md.append("")
    md.append("| case | PV definition | highest median PV_L (cm/s) | second | ratio |")
    md.append("|---|---|---|---|---|")
    for c in cases:
        for d in results[c.name]["defs"]:
            med = []
            for m in c.motions:
                v = sorted(x for x in (c.series[d][(m, t)] for t in c.teqs) if x is not None)
                if v:
                    med.append((percentile(v, 0.5), m))
            med.sort(reverse=True)
            if len(med) >= 2:
                md.append(f"| {c.name} | {DEF_NAMES[d]} | {med[0][1]} {med[0][0]:.0f} | {med[1][1]} {med[1][0]:.0f} "
                          f"| {med[0][0] / med[1][0]:.2f} |")
    md.append("")
    svg_name = os.path.basename(out) + ".svg"
    md.append(f"![CoV per T_eq]({svg_name})")
    md.append("")
    md.append("## Per T_eq")
    md.append("")
    md.append("CoV over the motions at each T_eq; P = share of the bootstrap resamples in which SI_L's CoV is below "
              "PV_L's (absolute definition).")
    md.append("")
    hdr = "| T_eq (s) |"
    sep = "|---|"
    for c in cases:
        r = results[c.name]
        hdr += f" {c.name} SI |" + "".join(f" {c.name} {d} |" for d in r["defs"]) + f" {c.name} P |"
        sep += "---|" * (2 + len(r["defs"]))
    md.append(hdr)
    md.append(sep)
    teqs = cases[0].teqs
    f3 = lambda x: "-" if x is None else f"{x:.3f}"
    for j, t in enumerate(teqs):
        row = f"| {t:.2f} |"
        for c in cases:
            r = results[c.name]
            row += f" {f3(r['point']['SI'][j])} |" + "".join(f" {f3(r['point'][d][j])} |" for d in r["defs"])
            p = r["p_below"]["PV abs"][j]
            row += f" {'-' if p is None else f'{p:.2f}'} |"
        md.append(row)
    with open(out + ".md", "w", encoding="utf-8") as f:
        f.write("\n".join(md) + "\n")


def write_svg(cases, results, out, runsafe):
    """The figure through runsafe's one figure layer (`runsafe figure`, schema runsafe-figure/1):
    one panel per case, the CoV per T_eq of SI_L and of each PV definition. A T_eq without a limit
    (no CoV) is left out of its line."""
    styles = {"SI": {"colour": "#000000", "width": 2.0, "dash": ""},
              "PV abs": {"colour": "#E69F00", "width": 2.0, "dash": "9 4"},
              "PV rel": {"colour": "#0072B2", "width": 2.0, "dash": "2 3"}}
    names = {"SI": "SI_L", "PV abs": "PV_L absolute", "PV rel": "PV_L relative"}
    panels = []
    for c in cases:
        r = results[c.name]
        series = []
        for name, vals in r["point"].items():
            pts = [(t, x) for t, x in zip(c.teqs, vals) if x is not None]
            series.append({"label": f"CoV of {names[name]}", "x": [t for t, _ in pts], "y": [x for _, x in pts],
                           "style": styles[name]})
        lab = f"{c.name}, {c.criterion}: mean SI {r['mean']['SI']:.3f}" + "".join(
            f", {d} {r['mean'][d]:.3f}" for d in r["defs"])
        panels.append({"title": lab, "x": {"label": "Equivalent natural period T_eq [s]"},
                       "y": {"label": "CoV of the motions' limits [–]", "min": 0},
                       "bands": [{"lo": 0.3, "hi": 0.5, "label": "paper: PV_L CoV 0.3–0.5"},
                                 {"lo": 0.09, "hi": 0.11, "label": "paper: SI_L CoV about 0.1"}],
                       "series": series})
    spec = {"schema": "runsafe-figure/1", "width": 900, "panel_height": 220, "shared_legend": True,
            "title": "Spread of the limits over the motions per T_eq: SI_L and the two PV definitions",
            "panels": panels}
    write_figure(spec, out + ".svg", runsafe)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", nargs=3, action="append", required=True, metavar=("NAME", "CRITERION", "CSV"),
                    help="a derivation CSV (absolute PV) of one vehicle and criterion")
    ap.add_argument("--case-relative", nargs=2, action="append", default=[], metavar=("NAME", "CSV"),
                    help="the same case derived with --pv-velocity relative (its own PV_L)")
    ap.add_argument("--case-report", nargs=2, action="append", default=[], metavar=("NAME", "REPORT"),
                    help="the case's derivation report: its mean CoVs are checked against the CSV")
    ap.add_argument("--relative-crest", help="a --pv-velocity relative CSV of the same motion set and grid: "
                    "PV_rel of the crest for the cases without their own relative derivation")
    ap.add_argument("--bootstrap", type=int, default=2000, help="resamples per case")
    ap.add_argument("--seed", type=int, default=20081012, help="seed of the resampling")
    ap.add_argument("--out", required=True, help="output prefix: PREFIX.md, PREFIX.svg")
    a = ap.parse_args()
    if a.bootstrap < 100:
        sys.exit("--bootstrap: at least 100 resamples")
    a.command_line = "scripts/stability-compare.py " + " ".join(
        (x if re.fullmatch(r"[A-Za-z0-9_./=:,+-]+", x) else f'"{x}"') for x in sys.argv[1:])
    cases = [Case(*c) for c in a.case]
    names = [c.name for c in cases]
    if len(set(names)) != len(names):
        sys.exit("--case: names must be unique")
    by = {c.name: c for c in cases}
    for n, p in a.case_relative:
        if n not in by:
            sys.exit(f"--case-relative {n}: no such case")
        by[n].set_relative(p, own=True)
    for c in cases:
        if "PV rel" not in c.series and a.relative_crest:
            c.set_relative(a.relative_crest, own=False)
    for n, p in a.case_report:
        if n not in by:
            sys.exit(f"--case-report {n}: no such case")
        by[n].report = p
        by[n].report_cov = check_report(by[n])
    if any(c.teqs != cases[0].teqs for c in cases):
        sys.exit("the cases have different T_eq grids")
    results = {c.name: analyse(c, a.bootstrap, a.seed) for c in cases}
    write_report(a, cases, results, a.out)
    write_svg(cases, results, a.out, default_runsafe())
    for c in cases:
        r = results[c.name]
        print(f"{c.name} ({c.criterion}): SI {fmt_ci(r['mean']['SI'], r['ci']['SI'])}" + "".join(
            f"; {d} {fmt_ci(r['mean'][d], r['ci'][d])} ratio {fmt_ci(r['ratio'][d], r['ratio_ci'][d], 2)}"
            for d in r["defs"]))
    print(f"wrote {a.out}.md, {a.out}.svg")


if __name__ == "__main__":
    main()
