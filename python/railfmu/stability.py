"""Hunting stability of the vehicle (a facade: linear stability in railfmu.analyses.linear, the
continuation in speed in railfmu.analyses.continuation, the EN 14363-style indicator in
railfmu.analyses.metrics).

``from railfmu.stability import linear_critical_speed, nonlinear_analysis, continuation,
en14363_indicator``."""
from .analyses.continuation import (KEPT_DIR, Branch, BranchStore, ContinuationFailed, Kick, NonlinearAnalysis,
                                    NonlinearCritical, branch_job, branch_settings, continuation, hunting,
                                    kept_continuation, kept_speeds, nonlinear_analysis, nonlinear_critical,
                                    refine_down, refine_up)
from .analyses.resume import SettingsMismatch
from .analyses.linear import (NDOF, LinearCritical, LinearSystem, ModeGrowth, damping_curve, least_damped,
                              linear_critical_speed, linear_system, mode_growth, parameter_vector, track_mode)
from .analyses.metrics import (EN_BAND_HZ, EN_STEP_M, EN_WINDOW_M, RECORD, en14363_indicator, sigmaY_limit,
                               sliding_rms, static_axle_load)
from .core.fmu import model_parameter
from .core.validation import speed_grid

__all__ = ["KEPT_DIR", "BranchStore", "ContinuationFailed", "kept_continuation", "kept_speeds", "SettingsMismatch",
           "Branch", "Kick", "NonlinearAnalysis", "NonlinearCritical", "branch_job", "branch_settings",
           "continuation", "hunting", "nonlinear_analysis", "nonlinear_critical", "refine_down", "refine_up", "NDOF",
           "LinearCritical", "LinearSystem", "ModeGrowth", "damping_curve", "least_damped", "linear_critical_speed",
           "linear_system", "mode_growth", "parameter_vector", "track_mode", "EN_BAND_HZ", "EN_STEP_M", "EN_WINDOW_M",
           "RECORD", "en14363_indicator", "sigmaY_limit", "sliding_rms", "static_axle_load", "model_parameter",
           "speed_grid"]
