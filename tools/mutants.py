"""The deliberate bugs of `make mutate` (tools/mutate.py), one row each.

A mutant is a name, the part of the project it belongs to, what the bug is, its edits (a file, an
exact source snippet that must occur exactly once in it, and the snippet's replacement) and the
tests that must catch it (pytest node ids or files, run with -x: the first failure kills the
mutant). Only those tests run, so the whole check stays at a few minutes.

When code moves, update the file of its rows; when the code of a snippet changes, update the
snippet: `make mutate` names every row whose snippet it cannot find before it runs anything. A
change to the physics, the stepper, the interface tables or the analysis adds the mutants that
would show its tests can fail (README.md, "Tests and the mutation check").
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Edit:
    path: str      #: file, relative to the repository root
    old: str       #: exact snippet, found exactly once in the file
    new: str       #: its replacement


@dataclass(frozen=True)
class Mutant:
    name: str
    area: str
    bug: str
    edits: tuple[Edit, ...]
    tests: tuple[str, ...]


def mutant(name: str, area: str, bug: str, edits: list[tuple[str, str, str]], tests: list[str]) -> Mutant:
    return Mutant(name, area, bug, tuple(Edit(*e) for e in edits), tuple(tests))


V = "tests/test_vehicle.py::"
WI = "tests/test_wheelset_inertia.py::"
DV = "tests/test_derivatives.py::"
RV = "fmu_src/vehicle/rv_physics.c"

MUTANTS = [
    # ---- physics (rv_physics.c; the reference is tests/reference_model.py) ----
    mutant("rail-lateral-sign", "physics", "the lateral rail input enters as u + y_r",
           [(RV, "const double u = q[2 * j] - rl->y, phi", "const double u = q[2 * j] + rl->y, phi")],
           [V + "test_shifting_both_rails_laterally_moves_the_vehicle_rigidly"]),
    mutant("rail-lateral-rate-sign", "physics", "the rail's lateral rate enters the slip as + dy_r/dt",
           [(RV, "const double vy = qd[2 * j] - rl->vy - v * phi;", "const double vy = qd[2 * j] + rl->vy - v * phi;")],
           [V + "test_outputs_satisfy_the_equations_of_motion_at_each_instant"]),
    mutant("rail-vertical-sign", "physics", "the rail's vertical position lengthens the primary springs",
           [(RV, "const double P = 2.0 * Gs + k1 * (s - 2.0 * rl->z)", "const double P = 2.0 * Gs + k1 * (s + 2.0 * rl->z)")],
           [V + "test_outputs_satisfy_the_equations_of_motion_at_each_instant"]),
    mutant("h_f-sign", "physics", "the primary lateral springs h_f above the truck centre",
           [(RV, "lat[rollT] += p->h_f;", "lat[rollT] -= p->h_f;")],
           [V + "test_suspension_matrices_follow_from_the_spring_end_points"]),
    mutant("h_f-sign-in-C-and-reference", "physics",
           "the same wrong sign of h_f in the C code and in the reference transcription",
           [(RV, "lat[rollT] += p->h_f;", "lat[rollT] -= p->h_f;"),
            ("tests/reference_model.py", "(rollT, hf)", "(rollT, -hf)")],
           [V + "test_suspension_matrices_follow_from_the_spring_end_points"]),
    mutant("wheel-load-levers-swapped", "physics", "eq. 16's lever weights of the two wheels swapped",
           [(RV, "wa = (b + e) / (2.0 * b), wb = (b - e) / (2.0 * b);", "wa = (b - e) / (2.0 * b), wb = (b + e) / (2.0 * b);")],
           [V + "test_outputs_satisfy_the_equations_of_motion_at_each_instant"]),
    mutant("static-wheel-load", "physics", "eq. 15 with a quarter of the truck mass instead of a half",
           [(RV, "0.5 * (0.25 * p->M_b + 0.5 * p->M_f + p->M_w) * p->g", "0.5 * (0.25 * p->M_b + 0.25 * p->M_f + p->M_w) * p->g")],
           [V + "test_static_equilibrium_is_exact"]),
    mutant("yaw-slip-sign", "physics", "the longitudinal slip with - b dphi/dt",
           [(RV, "const double vx = vgr * u + b * qd[2 * j + 1];", "const double vx = vgr * u - b * qd[2 * j + 1];")],
           [V + "test_trajectory_matches_numpy_newmark"]),
    # ---- stepper (newmark.c, gen_kernel.c) ----
    mutant("predictor-F_n", "stepper", "the force predictor 2 F_n - F_n-1 replaced by F_n",
           [("fmu_src/vehicle/newmark.c",
             "F[k] = 2.0 * s->F[k] - s->F_prev[k]; /* linear prediction */\n    for (int d = 0; d < s->nfix; d++) { /* what F",
             "F[k] = s->F[k]; /* linear prediction */\n    for (int d = 0; d < s->nfix; d++) { /* what F")],
           [V + "test_force_predictor_makes_one_iteration_enough_on_smooth_motion"]),
    mutant("acceleration-update", "stepper", "Newmark's acceleration update without - q''_n",
           [("fmu_src/vehicle/newmark.c", "qddn[i] = four_over_h2 * dq - four_over_h * s->qd[i] - s->qdd[i];", "qddn[i] = four_over_h2 * dq - four_over_h * s->qd[i];")],
           [V + "test_trajectory_matches_numpy_newmark"]),
    mutant("kernel-sum-order", "stepper", "the generated kernel sums flex F in the reverse order",
           [("fmu_src/tools/gen_kernel.c",
             'printf("    qn[%d] = base[%d]", i, i);\n        for (int k = 0; k < NM_MAX_F; k++) printf(" + flex[%d] * F[%d]", r * NM_MAX_F + k, k);\n        printf(";\\n");',
             'printf("    qn[%d] = base[%d]", i, i);\n        for (int k = NM_MAX_F - 1; k >= 0; k--) printf(" + flex[%d] * F[%d]", r * NM_MAX_F + k, k);\n        printf(";\\n");')],
           ["tests/test_stepper_regression.py::test_generated_kernel_is_bit_identical_to_the_loops"]),
    # ---- interface tables (gen_vr.py, the vehicle's glue, the wrapper's state masks) ----
    mutant("vr-macro-P_h2", "tables", "the generated value-reference macro of wheelset[j].P_h2 off by one",
           [("fmu_src/tools/gen_vr.py", 'out.append(f"#define VR_{macro}(i) ({vrs[0]} + ((i) - 1) * {stride})")',
             'out.append(f"#define VR_{macro}(i) ({vrs[0] + (macro == \'wheelset_P_h2\')} + ((i) - 1) * {stride})")')],
           ["tests/test_fmi_conformance.py::test_indexed_value_reference_macros_expand_to_the_model_description"]),
    mutant("vr-P_h2-in-the-glue", "tables", "wheelset[j].P_h2 written to the value reference after its own",
           [("fmu_src/vehicle/model.c", "val[VR_wheelset_P_h2(w)] = ct[j].P_h2;", "val[VR_wheelset_P_h2(w) + 1] = ct[j].P_h2;")],
           [V + "test_outputs_satisfy_the_equations_of_motion_at_each_instant"]),
    mutant("vr-qdd-off-by-one", "tables", "qdd[i] written to the value reference after its own",
           [("fmu_src/vehicle/model.c", "val[VR_qdd(i + 1)] = d->s.qdd[i];", "val[VR_qdd(i + 1) + 1] = d->s.qdd[i];")],
           [V + "test_outputs_satisfy_the_equations_of_motion_at_each_instant"]),
    mutant("railFy-sign", "tables", "railFy is the load on the wheelset, not on the rails",
           [("fmu_src/vehicle/model.c", "val[VR_wheelset_railFy(w)] = -ct[j].F_u;", "val[VR_wheelset_railFy(w)] = ct[j].F_u;")],
           [V + "test_outputs_satisfy_the_equations_of_motion_at_each_instant"]),
    mutant("tunable-as-fixed", "tables", "the generated table marks tunable parameters fixed",
           [("fmu_src/tools/gen_vr.py", '"tunable": "FMU_TUNABLE"', '"tunable": "FMU_FIXED"')],
           ["tests/test_fmi_conformance.py::test_tunable_change_is_validated_and_undone_when_refused"]),
    mutant("set-after-terminate", "tables", "fmi2SetReal allowed in the terminated state",
           [("fmu_src/common/fmi2_cs.c", "#define MASK_fmi2SetValue (FMU_ST_INSTANTIATED | FMU_ST_INIT_MODE | FMU_ST_STEP_COMPLETE)",
             "#define MASK_fmi2SetValue (FMU_ST_INSTANTIATED | FMU_ST_INIT_MODE | FMU_ST_STEP_COMPLETE | FMU_ST_TERMINATED)")],
           ["tests/test_fmi_conformance.py::test_every_function_checks_the_calling_sequence"]),
    mutant("fmi3-step-after-discard", "tables", "fmi3DoStep allowed in Step Discarded",
           [("fmu_src/common/fmi3_cs.c", "#define MASK_fmi3DoStep FMU_ST_STEP_COMPLETE",
             "#define MASK_fmi3DoStep (FMU_ST_STEP_COMPLETE | FMU_ST_STEP_FAILED)")],
           ["tests/test_fmi3.py::test_a_discarded_step_returns_fmi3discard_with_its_last_successful_time"]),
    mutant("fmi3-array-one-short", "tables", "an FMI 3 array is one element shorter in the generated table",
           [("fmu_src/tools/gen_fmi3.py", "length[v.vr] = len(v.elems)", "length[v.vr] = len(v.elems) - (len(v.elems) > 1)")],
           ["tests/test_fmi3.py::test_outputs_are_bit_identical_to_fmi2_through_fmpy_fmu3slave"]),
    # ---- bridge ----
    mutant("bridge-forcing-from-the-far-end", "bridge", "the modal forcing shape sin(n pi (L - x) / L): even modes flip",
           [("fmu_src/bridge/model.c", "bb_shapes(&d->vert, x[j], sn, NULL);",
             "bb_shapes(&d->vert, d->vert.L - x[j], sn, NULL);")],
           ["tests/test_bridge.py::test_crawling_load_follows_the_static_deflection_under_it"]),
    mutant("bridge-rate-sign", "bridge", "the rail rate under a load w_t - v w_x",
           [("fmu_src/bridge/bridge_beam.c", "*wdot += b->qd[k] * sn[k] + v * b->q[k] * kn * cn[k];",
             "*wdot += b->qd[k] * sn[k] - v * b->q[k] * kn * cn[k];")],
           ["tests/test_bridge.py::test_crawling_load_follows_the_static_deflection_under_it"]),
    mutant("bridge-discard-keeps-the-vertical-step", "bridge",
           "a discarded step at an unchanged H leaves the vertical beam's new modal state in place",
           [("fmu_src/bridge/model.c",
             "memcpy(vert->q, modal_old[0], nb); memcpy(vert->qd, modal_old[1], nb); memcpy(vert->qdd, modal_old[2], nb);",
             "/* not restored */")],
           ["tests/test_bridge.py::test_a_discarded_step_leaves_every_byte_of_the_state"]),
    mutant("bridge-forcing-lists-end-positions", "bridge",
           "the forcing at the step's start takes the loads on the span at its end (entering loads a step early)",
           [("fmu_src/bridge/model.c", "&& bb_on_span(vert, x[k])) load0[n0++] = k;",
             "&& bb_on_span(vert, x_end[k])) load0[n0++] = k;")],
           ["tests/test_bridge_reference.py", "tests/test_bridge.py"]),
    # ---- track ----
    mutant("track-omega_c", "track", "the spectra's Omega_c 5 % high",
           [("fmu_src/track/track_irreg.c", "OM_C = 0.8246,", "OM_C = 0.8658,")],
           ["tests/test_track.py::test_harmonic_amplitudes_are_sqrt_2_S_dOmega"]),
    mutant("track-A_v", "track", "A_v 15 % low",
           [("fmu_src/track/track_irreg.c", "A_V[3] = {0.0, 4.032e-7, 1.080e-6};", "A_V[3] = {0.0, 3.427e-7, 0.918e-6};")],
           ["tests/test_track.py::test_harmonic_amplitudes_are_sqrt_2_S_dOmega"]),
    mutant("track-outputs-lag", "track", "the outputs at the wheelsets' positions at t, not t + H",
           [("fmu_src/track/model.c", "x_end[j - 1] = in->s.val[VR_wheelset_x(j)] + d->v * H;",
             "x_end[j - 1] = in->s.val[VR_wheelset_x(j)];")],
           ["tests/test_track.py::test_rates_are_speed_times_slope_and_outputs_lead_by_v_H"]),
    mutant("track-curvature-basis", "track", "a coefficient of the quintic curvature basis wrong",
           [("fmu_src/track/track_irreg.c", "const double f2 = 3.0 * u - 12.0 * u2 + 10.0 * u3;",
             "const double f2 = 3.0 * u - 12.0 * u2 + 9.0 * u3;")],
           [WI + "test_track_rail_acceleration_is_v2_times_the_level_curvature"]),
    mutant("safety-flags-stuck", "safety", "the safety check's quick exit ignores the flags set: an overstress never ends",
           [("fmu_src/vehicle/model.c", "if (!flagged && !(P_min < 0.0) && !(Ph_max > bound)) return;",
             "if (!(P_min < 0.0) && !(Ph_max > bound)) return;")],
           ["tests/test_rail_compliance.py::test_a_lifting_wheel_and_an_overstressed_flange_are_logged_as_warnings"]),
    # ---- the unsprung mass on the rail, input interpolation and output derivatives ----
    mutant("wheelset-inertia-sign", "rail acceleration", "the friction's total wheel load with + M_w az",
           [(RV, "+ c1 * (sd - 2.0 * rl->vz) - Mw * rl->az;", "+ c1 * (sd - 2.0 * rl->vz) + Mw * rl->az;")],
           [WI + "test_rail_force_is_static_load_plus_primary_forces_less_the_wheelset_inertia"]),
    mutant("wheelset-inertia-wheels", "rail acceleration", "the wheel loads P_1, P_2 without the wheelset's inertia",
           [(RV, "const double inertia = 0.5 * p->M_w * rl->az;", "const double inertia = 0.0 * p->M_w * rl->az;")],
           [WI + "test_rail_force_is_static_load_plus_primary_forces_less_the_wheelset_inertia"]),
    mutant("bridge-az-convective", "rail acceleration", "the Coriolis term v w_xt instead of 2 v w_xt",
           [("fmu_src/bridge/bridge_beam.c", "+ 2.0 * v * kn * b->qd[k] * cn[k];", "+ 1.0 * v * kn * b->qd[k] * cn[k];")],
           [WI + "test_bridge_rail_acceleration_is_the_second_derivative_along_the_moving_load"]),
    mutant("interpolation-at-substep-start", "derivatives", "the vehicle's sub-steps take the interpolated rail at their start",
           [("fmu_src/vehicle/model.c", "k + 1 == n ? H : (double)(k + 1) * hs", "(double)k * hs")],
           [DV + "test_vehicle_ramp_in_one_step_equals_small_steps_given_the_ramp_at_each"]),
    mutant("bridge-force-derivative-ignored", "derivatives", "the Bridge holds its forces whatever their derivatives",
           [("fmu_src/bridge/model.c", "const double dz = der[VR_load_Fz(k + 1)]",
             "const double dz = 0.0 * der[VR_load_Fz(k + 1)]")],
           [DV + "test_bridge_force_ramp_in_one_step_is_the_exact_ramp_response"]),
    mutant("second-order-input-derivative", "derivatives", "an input derivative of order 2 taken as the first",
           [("fmu_src/common/fmu_core.c", "if (order[k] != 1)", "if (order[k] < 1)")],
           [DV + "test_refused_input_derivatives_name_the_variable_and_change_nothing"]),
    mutant("railFz-rate-without-inertia", "derivatives", "railFz' without the wheelset's inertia term -M_w times the rail's jerk",
           [(RV, "const double inertia = 0.5 * p->M_w * rr->az;", "const double inertia = 0.0 * p->M_w * rr->az;")],
           [DV + "test_vehicle_output_derivatives_match_finite_differences_of_the_outputs"]),
    mutant("bridge-jerk-convective", "derivatives", "the load's third derivative with 2 v w_xtt instead of 3 v w_xtt",
           [("fmu_src/bridge/bridge_beam.c", "(3.0 * v * kn * b->qdd[k]", "(2.0 * v * kn * b->qdd[k]")],
           [DV + "test_bridge_output_derivatives_match_finite_differences_of_the_outputs"]),
    # ---- classifier ----
    mutant("section-spread-halved", "classifier", "SECTION_SPREAD 0.01",
           [("python/railfmu/analyses/classify.py", "SECTION_SPREAD = 0.02", "SECTION_SPREAD = 0.01")],
           ["tests/test_classify.py::test_section_spread_threshold"]),
    mutant("decay-fraction-halved", "classifier", "DECAY_FRACTION 0.05",
           [("python/railfmu/analyses/classify.py", "DECAY_FRACTION = 0.10", "DECAY_FRACTION = 0.05")],
           ["tests/test_classify.py::test_decay_fraction_threshold"]),
    mutant("min-cycles", "classifier", "MIN_CYCLES 3",
           [("python/railfmu/analyses/classify.py", "MIN_CYCLES = 4", "MIN_CYCLES = 3")],
           ["tests/test_classify.py::test_min_cycles_threshold"]),
    mutant("transient-fraction", "classifier", "TRANSIENT_FRACTION 0.3",
           [("python/railfmu/analyses/classify.py", "TRANSIENT_FRACTION = 0.25", "TRANSIENT_FRACTION = 0.3")],
           ["tests/test_classify.py::test_end_ratio_threshold"]),
    # ---- sweep, assessment, streaming ----
    mutant("rms-over-the-run", "sweep", "rms_q1_mm over the whole run instead of the window",
           [("python/railfmu/analyses/metrics.py", "rms_q1_mm=float(np.sqrt(np.mean(q1[m] ** 2))) * 1e3,",
             "rms_q1_mm=float(np.sqrt(np.mean(q1 ** 2))) * 1e3,")],
           ["tests/test_sweep.py::test_window_metrics_of_a_constructed_run"]),
    mutant("hunting-over-the-window", "sweep", "hunting judged over the whole window, not its last 2 s",
           [("python/railfmu/analyses/metrics.py", "hunting=bool(u_tail.max() >= HUNTING_FRACTION * clearance),",
             "hunting=bool(u.max() >= HUNTING_FRACTION * clearance),")],
           ["tests/test_sweep.py::test_window_metrics_of_a_constructed_run"]),
    mutant("resume-reruns-finished-cases", "sweep", "a rerun runs the finished cases again",
           [("python/railfmu/analyses/sweep.py", 'todo = sorted((c for c in cases if c["case"] not in done),',
             "todo = sorted((c for c in cases),")],
           ["tests/test_sweep.py::test_failing_case_is_recorded_and_the_others_finish"]),
    mutant("yq-mean-partial-windows", "assessment", "Y/Q's 2 m mean over the record after the settle time alone",
           [("python/railfmu/analyses/assessment.py", "                sel = m[n - 1:]\n",
             "                sel = m[n - 1:] & (np.arange(len(means)) >= int(np.argmax(m)))\n")],
           ["tests/test_assessment.py::test_yq_2m_mean_counts_whole_windows_and_refuses_a_coarse_record"]),
    mutant("en-filter-start", "sweep", "the EN band-pass started from rest instead of its first sample's steady state",
           [("python/railfmu/analyses/metrics.py", "prev = np.full(2, y[0])", "prev = np.zeros(2)")],
           ["tests/test_stability.py::test_bandpass_filter_is_scipys_butterworth"]),
    mutant("sperling-vertical", "assessment", "the vertical Sperling weighting B_h * 1.25 instead of B_h / 1.25",
           [("python/railfmu/analyses/assessment.py", "return bh / 1.25", "return bh * 1.25")],
           ["tests/test_assessment.py::test_sperling_wz_of_a_pure_sine"]),
    mutant("stream-keeps-every-block", "streaming", "the streaming driver keeps every block it yields",
           [("python/railfmu/core/stream.py", "rows, error = None, None", "rows, error, held = None, None, []"),
            ("python/railfmu/core/stream.py", "yield rows.take()                    # a copy",
             "held.append(rows.take())\n                    yield held[-1]  # a copy")],
           ["tests/test_streaming.py::test_streaming_memory_does_not_grow_with_duration"]),
    # ---- the compiled co-simulation loop ----
    mutant("compiled-loop-time-carried", "co-simulation", "the compiled loop's step start carried from the instance's time",
           [("fmu_src/cosim/cosim_loop.c", "const double t = s->t0 + (double)k * s->H; /* the Python loop's t0 + k * H */",
             "const double t = k == 0 ? s->t0 : s->comp[0].time;")],
           ["tests/test_compiled_loop.py::test_the_same_calls_in_the_same_order_and_the_same_stop"]),
    mutant("compiled-jacobi-reads-reversed", "co-simulation", "Jacobi's outputs read in reverse component order",
           [("fmu_src/cosim/cosim_loop.c", """            for (i = 0; i < s->n_comp; i++)
                if ((st = get_outputs(&s->comp[i], s->Y)) > fmi2Warning)""",
             """            for (i = s->n_comp; i-- > 0;)
                if ((st = get_outputs(&s->comp[i], s->Y)) > fmi2Warning)""")],
           ["tests/test_compiled_loop.py::test_the_same_calls_in_the_same_order_and_the_same_stop"]),
    mutant("compiled-records-a-step-early", "co-simulation", "the compiled loop records after steps k with k % n == 0",
           [("fmu_src/cosim/cosim_loop.c", "if ((unsigned long long)(k + 1) % s->record_every == 0) {",
             "if ((unsigned long long)k % s->record_every == 0) {")],
           ["tests/test_compiled_loop.py::test_compiled_loop_records_bit_identical_results"]),
    mutant("adaptive-rail-element-held", "stepper", "the adaptive step's trial steps see no rail element step (length 0)",
           [("fmu_src/vehicle/model.c", "d->lat_h = tau - c->tau; /* the trial step's length, for the rail element in the forces */",
             "d->lat_h = 0.0; /* the trial step's length, for the rail element in the forces */")],
           ["tests/test_rail_compliance.py::test_the_adaptive_step_carries_the_rail_element_through_the_first_impacts"]),
]
