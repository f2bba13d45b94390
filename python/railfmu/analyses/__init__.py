"""The analyses layer: what is measured on runs (metrics: window metrics, the EN 14363-style
indicator, the hunting criterion), the motion classifier (classify), linear stability (linear),
the continuation in speed (continuation), speed sweeps (sweep, and their table on disk,
sweep_table), ride and safety figures (assessment), bridge crossings (bridge), a single run
streamed to disk and summarised as it goes (single_run) and what the long runs keep on disk so
that a rerun resumes them (resume).

It imports the core and the co-simulation layers, never the report, the plots or the command
line (README.md, "Architecture")."""
