"""Co-simulation: trains of RailVehicle FMUs with the Bridge and Track FMUs, over fmpy.

Layers: the fixed-step master and its validated connections (railfmu.cosim.master, with its
compiled loop in railfmu.cosim.compiled and strong coupling in railfmu.cosim.schemes), the
components it steps (railfmu.cosim.components: an FMU instance, a measured track profile), the
trains on a bridge and/or an irregular track (railfmu.cosim.trains: build_system, cosimulate) and
the same systems written as SSP files (railfmu.cosim.ssp). This package re-exports the names of
the master, the components and the trains, so that ``from railfmu.cosim import cosimulate,
Master, Connection`` works.
"""
from .components import RAIL, FMUComponent, ProfileComponent
from .master import Connection, CouplingError, CouplingWarning, Master, Variable, validate_connections
from .schemes import StrongCoupling, StrongStats
from .trains import (BRIDGE_RECORD, MAX_LOADS, TRACK_RECORD, VEHICLE_RECORD, VEHICLE_SPACING, CosimResult,
                     TrackSpec, bridge_passage, build_system, check_bridge_reached, cosimulate, default_duration,
                     start_values_of, track_name, truck_centre_offset, vehicle_name, wheelset_offsets)
from ..core.fmu import N_WHEELSETS, fmu_path
from ..core.units import KMH

__all__ = ["RAIL", "FMUComponent", "ProfileComponent", "Connection", "CouplingError", "CouplingWarning", "Master",
           "Variable", "validate_connections", "StrongCoupling", "StrongStats", "BRIDGE_RECORD", "MAX_LOADS", "TRACK_RECORD", "VEHICLE_RECORD",
           "VEHICLE_SPACING", "CosimResult", "TrackSpec", "bridge_passage", "build_system", "check_bridge_reached",
           "cosimulate", "default_duration", "start_values_of", "track_name", "truck_centre_offset", "vehicle_name",
           "wheelset_offsets", "N_WHEELSETS", "fmu_path", "KMH"]
