"""The figures (railfmu.plots and the report's) and the report's text (railfmu.report), without
image comparison: the data each figure draws, its labels and titles, and the report's sentences
and table cells, from small synthetic results whose right answer is known by construction."""
from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from railfmu import plots, report
from railfmu.analyses.continuation import Kick, NonlinearCritical
from railfmu.analyses.linear import LinearCritical, ModeGrowth
from railfmu.analyses.metrics import metrics_dtype
from railfmu.core.fmu import WHEELSETS

T = np.linspace(0.0, 10.0, 1001)


def vehicle(q0: float = 68e3, dip: float = 0.0, yq_peak: float = 0.0, at: float = 5.0) -> np.ndarray:
    """Outputs of one vehicle: every wheel load q0 (N) except wheel 2 of wheelset 3, which dips by
    `dip` N at t = `at`; every lateral force zero except wheel 1 of wheelset 2, whose Y = P_h1 + F_y1
    reaches yq_peak * q0 at t = `at`; qdd's zero."""
    names = ["time"] + [f"wheelset[{j}].{x}" for j in WHEELSETS for x in ("P_1", "P_2", "P_h1", "P_h2", "F_y1", "F_y2")]
    names += [f"qdd[{i}]" for i in (19, 20, 22, 23)]
    v = np.zeros(len(T), dtype=[(n, float) for n in names])
    v["time"] = T
    bump = np.exp(-((T - at) / 0.1) ** 2)
    for j in WHEELSETS:
        v[f"wheelset[{j}].P_1"] = q0
        v[f"wheelset[{j}].P_2"] = q0
    v["wheelset[3].P_2"] = q0 - dip * bump
    v["wheelset[2].P_h1"] = yq_peak * q0 * bump
    return v


def train(n: int, lowest: int, highest: int) -> SimpleNamespace:
    """n vehicles; vehicle `lowest` (0-based) unloads a wheel by 50 kN, vehicle `highest` has Y/Q 1.5."""
    vs = [vehicle(dip=50e3 if k == lowest else 5e3, yq_peak=1.5 if k == highest else 0.3) for k in range(n)]
    return SimpleNamespace(vehicles=vs, tracks=[])


def capture(monkeypatch, module) -> list:
    """Replace `module`'s save_figure by one that keeps the figure (the figure is not written)."""
    figs = []

    def keep(fig, path, dpi=110):
        figs.append(fig)
        return path
    monkeypatch.setattr(module, "save_figure", keep)
    return figs


def texts(fig) -> str:
    """Every title, axis label, legend entry and text of a figure, joined."""
    out = [fig.texts and " ".join(t.get_text() for t in fig.texts) or ""]
    for ax in fig.axes:
        out += [ax.get_title(), ax.get_xlabel(), ax.get_ylabel()] + [t.get_text() for t in ax.texts]
        leg = ax.get_legend()
        if leg is not None:
            out += [t.get_text() for t in leg.get_texts()]
    return "\n".join(out)


# ---------------------------------------------------------------------------- wheel loads ----

def test_wheel_loads_cover_every_vehicle_and_name_the_ones_drawn():
    res = train(8, lowest=5, highest=2)
    w = plots.wheel_load_series(res)
    assert w["lowest_q"] == 5 and w["largest_yq"] == 2
    assert np.min(w["Q_min"]) == pytest.approx(68e3 - 50e3, rel=1e-6)   # vehicle 6's dip, past the first two
    assert np.max(w["Q_max"]) == pytest.approx(68e3)
    assert np.max(w["YQ_max"]) == pytest.approx(1.5, rel=1e-6)
    assert np.array_equal(w["YQ_max_vehicle"], np.max([r for j in WHEELSETS for r in
                                                        plots.y_over_q(res.vehicles[2], j)], axis=0))
    txt = texts(plots.wheels_figure(res, 1.2, "8 vehicles at 250 km/h"))
    assert "all 8 vehicles" in txt and "vehicle 6 (lowest Q)" in txt and "vehicle 3 (largest Y/Q)" in txt
    assert "Nadal limit 1.20" in txt and "Q = 0 (wheel lift)" in txt       # 18 kN of 68: lift is near
    assert "Q = 0" not in texts(plots.wheels_figure(train(2, 5, 1), 1.2, ""))   # 63 kN of 68: not drawn


def test_wheel_loads_refuse_vehicles_sampled_at_other_times():
    res = train(2, 0, 1)
    res.vehicles[1] = res.vehicles[1][::2]
    with pytest.raises(ValueError, match="different times"):
        plots.wheel_load_series(res)


# ---------------------------------------------------------------------- body accelerations ----

def test_body_accelerations_name_the_vehicle_and_mark_the_settle_time():
    res = train(20, 0, 0)
    fig = plots.track_figure(res, 8.75, "250 km/h, low", settle=3.0)
    txt = texts(fig)
    assert "vehicle 1 of 20" in txt and "settle 3 s" in txt
    for ax in fig.axes:        # a vertical line at t = 3 s on every panel
        assert any(len(line.get_xdata()) == 2 and np.allclose(line.get_xdata(), [3.0, 3.0]) for line in ax.get_lines())
    fig4 = plots.track_figure(res, 8.75, "", vehicle=3)
    assert "vehicle 4 of 20" in texts(fig4) and "leading" not in texts(fig4)
    with pytest.raises(ValueError, match="vehicle = 20"):
        plots.track_figure(res, 8.75, "", vehicle=20)


# -------------------------------------------------------------------------- time histories ----

def test_run_time_histories_draw_the_flange_clearance_on_q1():
    res = np.zeros(len(T), dtype=[(n, float) for n in ["time", "q[1]", "q[2]", "q[19]", "q[23]"]])
    res["time"] = T
    fig = plots.time_histories_figure(res, "250 km/h", clearance=0.0091)
    levels = sorted(float(line.get_ydata()[0]) for line in fig.axes[0].get_lines()[1:])
    assert levels == pytest.approx([-9.1, 9.1])
    assert "±d = ±9.1 mm" in texts(fig)
    assert all(len(ax.get_lines()) == 1 for ax in fig.axes[1:])      # d belongs to q1 only
    assert len(plots.time_histories_figure(res).axes[0].get_lines()) == 1


# ------------------------------------------------------------------------------- resonance ----

def test_resonance_labels_are_not_under_the_star_and_do_not_say_d(monkeypatch):
    figs = capture(monkeypatch, plots)
    speeds = np.arange(150.0, 351.0, 10.0)
    peaks = 0.5 + 3.0 * np.exp(-((speeds - 300.0) / 15.0) ** 2)      # largest at the i = 1 resonance speed
    plots.plot_resonance(speeds, peaks, [(1, 300.0 / 3.6), (2, 150.0 / 3.6)], "r.png", "t")
    fig = figs[0]
    ax = fig.axes[0]
    labels = [t for t in ax.texts if "n0" in t.get_text()]
    assert [t.get_text().strip() for t in labels] == ["n0·s/1", "n0·s/2"]
    assert "n0·d" not in texts(fig) and "vehicle spacing" in texts(fig)
    fig.canvas.draw()
    star = next(line for line in ax.get_lines() if line.get_marker() == "*")
    box = star.get_window_extent(fig.canvas.get_renderer())
    for t in labels:
        assert not box.overlaps(t.get_window_extent(fig.canvas.get_renderer()))


# ----------------------------------------------------------------------------- bifurcation ----

def branch(speeds, amplitude):
    b = np.zeros(len(speeds), dtype=[("speed_kmh", float), ("max_abs_q1_mm", float), ("max_abs_u_mm", float)])
    b["speed_kmh"], b["max_abs_q1_mm"], b["max_abs_u_mm"] = speeds, amplitude, amplitude
    return b


def test_bifurcation_draws_the_refinement_apart_from_the_coarse_branch(monkeypatch):
    coarse = np.arange(300.0, 59.0, -10.0)
    k = int(np.flatnonzero(coarse == 90.0)[0])
    fine = np.array([88.0, 86.0, 84.0, 82.0])
    speeds = np.concatenate([coarse[:k + 1], fine, coarse[k + 1:]])       # the order the branch was run in
    amp = np.where(speeds >= 90, 9.0, 1e-5)
    amp[np.isin(speeds, fine)] = 9.0                                     # the refinement still hunts
    down = branch(speeds, amp)
    c, f = report.split_refinement(down, coarse)
    assert np.array_equal(f["speed_kmh"], np.sort(fine))
    assert np.array_equal(c["speed_kmh"], np.sort(coarse))

    figs = capture(monkeypatch, report)
    up = branch(np.arange(160.0, 301.0, 10.0), 1e-5)
    sw = np.zeros(2, dtype=[("speed_kmh", float), ("max_abs_q1_mm", float), ("motion", "U10")])
    sw["speed_kmh"], sw["max_abs_q1_mm"], sw["motion"] = (160.0, 300.0), (1e-4, 9.0), ("stable", "periodic")
    report.figure_bifurcation("b.png", sw, down, up, down_check=down, v_linear=225.0, clearance=0.0091, down_speeds=coarse,
                              up_speeds=np.arange(160.0, 301.0, 10.0))
    ax = figs[0].axes[0]
    for line in ax.get_lines():
        x = np.asarray(line.get_xdata(), float)
        if line.get_linestyle() not in ("None", "") and len(x) > 2:      # a joined series
            joined_fine = np.isin(x, fine)
            assert not joined_fine.any() or joined_fine.all(), line.get_label()
            assert np.all(np.diff(x) > 0), line.get_label()
    assert "boundary refined" in texts(figs[0])


# --------------------------------------------------------------------------------- report ----

def test_report_timing_after_a_resume_does_not_claim_the_sweep_ran():
    timing = {"linear analysis": 12.0, "sweep": 0.1, "total": 50.0}
    fresh = report.timing_table(timing, dict(cases=0, total=15, elapsed_s=0.0, recorded=False))
    assert "| sweep | 0.1 |" in fresh
    assert report.resumed_sentence(None) == "Every number below was measured in this run."
    resumed = dict(cases=15, total=15, elapsed_s=2710.4, recorded=True)
    tab = report.timing_table(timing, resumed)
    assert "| sweep | 0.1 |" not in tab
    assert "| sweep, 0 speeds computed in this run | 0.1 |" in tab
    assert "15 speeds resumed from an earlier run (not run again) | - (2710.4 summed over the cases" in tab
    assert "except 15 of the 15 sweep speeds" in report.resumed_sentence(resumed)
    partly = report.timing_table(timing, dict(cases=1, total=15, elapsed_s=float("nan"), recorded=False))
    assert "14 speeds computed in this run" in partly and "1 speed resumed" in partly and "not recorded" in partly


def test_resumed_cases_reads_the_finished_rows(tmp_path):
    (tmp_path / "sweep.csv").write_text("case,speed_kmh,elapsed_s,error\nv=160,160,181.5,\nv=170,170,3.0,"
                                        "FMUError: x\nv=180,180,179.25,\nv=19")      # a partly written last line
    assert report.resumed_cases(tmp_path) == {"v=160": 181.5, "v=180": 179.25}
    assert report.resumed_cases(tmp_path / "none") == {}


@pytest.mark.parametrize("duration, words", [(30.0, "shorter than the paper's shortest"), (60.0, "its lower end"),
                                             (120.0, "within that range"), (180.0, "its upper end"),
                                             (240.0, "longer than its longest")])
def test_report_compares_the_run_length_with_the_papers_one_to_three_minutes(duration, words):
    text = report.run_length_text(duration)
    assert words in text and "60-180 s" in text


def test_report_flange_column_and_frequencies_are_readable():
    assert report.wheelsets_text("1234") == "1, 2, 3, 4"
    assert report.wheelsets_text("34") == "3, 4"
    assert report.wheelsets_text("") == "-"
    floor_mm = report.FREQUENCY_FLOOR * 1e3
    assert report.frequency_text(0.5, 1e-18) == "-"
    assert report.frequency_text(0.5, 0.5 * floor_mm) == "-"
    assert report.frequency_text(2.213, 2.0 * floor_mm) == "2.213"
    assert report.frequency_text(2.213, 9.1) == "2.213"
    assert report.frequency_text(2.2, float("nan")) == "-"
    assert report.frequency_text(float("nan"), 9.1) == "-"


def report_data(duration: float, resumed: dict | None) -> report.ReportData:
    """A synthetic report: 15 sweep speeds 160-300 km/h, stable (decayed to 1e-18 mm, where the
    spectral peak reads 0.5 Hz) up to 220, hunting with flange contact on every wheelset above."""
    speeds = np.arange(160.0, 301.0, 10.0)
    rows = np.zeros(len(speeds), dtype=metrics_dtype())
    hunt = speeds >= 230
    rows["speed_kmh"] = speeds
    rows["motion"] = np.where(hunt, "periodic", "stable")
    rows["hunting"] = rows["flange_contact"] = rows["steady"] = hunt
    rows["max_abs_q1_mm"] = np.where(hunt, 9.1, 1e-18)
    rows["max_abs_u_mm"] = rows["max_abs_q1_run_mm"] = rows["max_abs_q1_mm"]
    rows["rms_q1_mm"] = rows["max_abs_q1_mm"] / 2
    rows["max_abs_q19_mm"] = np.where(hunt, 5.0, 1e-18)
    rows["frequency_hz"] = rows["crossing_frequency_hz"] = rows["frequency_u_hz"] = np.where(hunt, 2.2, 0.5)
    rows["flange_wheelsets"] = np.where(hunt, "1234", "")
    rows["first_flange_s"] = np.where(hunt, 5.0, np.nan)
    rows["envelope_change"] = np.where(hunt, 0.01, -0.5)
    rows["section_spread"], rows["section_period"] = 0.001, 1
    rows["sigmaY_rms_kN"], rows["sigmaY_limit_kN"] = np.where(hunt, 30.0, 0.0), 27.69
    branch = np.zeros(len(speeds), dtype=metrics_dtype() + [("t_end_s", float)])
    for name in rows.dtype.names:
        branch[name] = rows[name]
    grid = np.arange(60.0, 301.0, 10.0)
    curve = np.zeros(len(grid), dtype=[(n, float) for n in ("speed_kmh", "max_real_per_s", "frequency_hz",
                                                            "hunting_mode_real_per_s", "hunting_mode_frequency_hz")])
    curve["speed_kmh"], curve["max_real_per_s"], curve["frequency_hz"] = grid, (grid - 226.7) / 1000, 2.0
    names = ("frequency", "bifurcation", "histories", "poincare", "en14363")
    params = {"h": 1e-4, "lambda": 0.01, "epsilon": 0.01, "qd_start[23]": 0.01}
    return report.ReportData(
        sweep=rows, failed=[], down=branch[::-1], up=branch, critical=NonlinearCritical(230.0, 220.0, 230.0, 220.0),
        critical_check=NonlinearCritical(230.0, 220.0, None, None),
        linear=LinearCritical(226.7, 2.1, complex(0.0, 13.2)), mode_checks=[ModeGrowth(224.7, -0.01, -0.01, 2.1, 2.1)],
        curve=curve, conclusions=report.conclusions(rows, 226.7, 0.0091),
        figures={n: Path(f"{n}.png") for n in names}, timing={"linear analysis": 12.0, "sweep": 0.1, "total": 50.0},
        settings=dict(duration=duration, dwell=60.0, up_dwell=120.0, step=10.0, fine=2.0, bottom=60.0, top=300.0,
                      kick=Kick(), d=0.0091, params=params, overrides={}, guid="{x}", fmi_version="2.0", resumed=resumed))


def test_report_text_after_a_resume_with_readable_cells():
    text = report._render(report_data(30.0, dict(cases=15, total=15, elapsed_s=2710.4, recorded=True)))
    assert "Every number below was measured in this run, except 15 of the 15 sweep speeds" in text
    assert "| sweep | 0.1 |" not in text and "resumed from an earlier run (not run again)" in text
    assert "30 s is shorter than the paper's shortest run" in text and "upper end" not in text
    assert "1234" not in text and "| 1, 2, 3, 4 |" in text
    stable = next(line for line in text.splitlines() if line.startswith("| 160 | stable |"))
    assert "0.500" not in stable and "| - | - |" in stable
    hunting = next(line for line in text.splitlines() if line.startswith("| 250 | periodic |"))
    assert "| 2.200 | 2.200 |" in hunting
    fresh = report._render(report_data(180.0, None))
    assert "Every number below was measured in this run.\n" in fresh and "| sweep | 0.1 |" in fresh
    assert "180 s is its upper end" in fresh
    data = report_data(180.0, None)
    data.settings["fine"] = None                  # make_report(fine_step_kmh=None): no refinement
    assert "no refinement below the last hunting speed" in report._render(data)


def test_report_time_histories_draw_the_flange_clearance_on_q1(monkeypatch):
    figs = capture(monkeypatch, report)
    res = np.zeros(len(T), dtype=[(n, float) for n in ["time", "q[1]", "q[2]", "q[19]", "q[23]"]])
    res["time"] = T
    report.figure_time_histories("h.png", {230.0: res, 250.0: res}, clearance=0.0091)
    axes = np.array(figs[0].axes).reshape(4, 2)
    for ax in axes[0]:
        assert sorted(float(line.get_ydata()[0]) for line in ax.get_lines()[1:]) == pytest.approx([-9.1, 9.1])
    assert all(len(ax.get_lines()) == 1 for ax in axes[1:].ravel())


def test_report_says_when_the_run_is_too_short_for_the_hunting_amplitude():
    assert "leaving 146 s of flange-bounded motion" in report.hunting_onset_text(24.0, 240.0, 180.0)
    short = report.hunting_onset_text(24.8, 240.0, 30.0)
    assert "leaving" not in short and "inside the last 10 s window" in short
    rows = np.zeros(3, dtype=metrics_dtype())
    rows["speed_kmh"], rows["envelope_change"] = (240.0, 250.0, 260.0), (3.16, 8.25, 0.019)
    rows["steady"] = np.abs(rows["envelope_change"]) < 0.1
    text = report.steadiness_text(rows)
    assert "at 1 of 3 hunting speeds; not at 240, 250 km/h, where it changes by up to 825.0%" in text
    rows["envelope_change"], rows["steady"] = (0.05, -0.02, 0.019), True
    assert "at most 5.0% at every hunting speed: a quasi-steady amplitude" in report.steadiness_text(rows)
