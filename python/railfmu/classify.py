"""The motion classifier (a facade: the code is in railfmu.analyses.classify).

``from railfmu.classify import classify_motion``."""
from .analyses.classify import (DECAY_FRACTION, DECAY_R2, LABELS, MAX_PERIOD, MIN_CYCLES, SECTION_SPREAD, TRANSIENT_FRACTION,
                                VEHICLE_FLOOR, Motion, classify_motion, classify_vehicle, cycle_amplitudes,
                                envelope_fit, poincare_section, section_period, section_spreads, upward_crossings)

__all__ = ["DECAY_FRACTION", "DECAY_R2", "LABELS", "MAX_PERIOD", "MIN_CYCLES", "SECTION_SPREAD", "TRANSIENT_FRACTION", "VEHICLE_FLOOR",
           "Motion", "classify_motion", "classify_vehicle", "cycle_amplitudes", "envelope_fit", "poincare_section",
           "section_period", "section_spreads", "upward_crossings"]
