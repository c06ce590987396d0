"""Post-processing package of the CFD-DEM project.

Modules (each usable as a library; the ones marked *cmd* also as ``python -m scripts.<name>``):

* :mod:`scripts.dump`      -- streaming readers/writers for LIGGGHTS ``dump custom`` text files
  and particle VTK files (meshio).
* :mod:`scripts.foam`      -- OpenFOAM fields through foamlib.
* :mod:`scripts.grid`      -- the binning grid (chute-aligned axes, eq. 3 cells).
* :mod:`scripts.averaging` -- eq. (3) time averages, depth, cross-sectional profiles, Froude number.
* :mod:`scripts.coarse`    -- Gaussian coarse graining (MercuryDPM style).
* :mod:`scripts.steady`    -- steady-state detection from particle count / mass-flux series.
* :mod:`scripts.profiles`  -- *cmd* dumps -> profile CSV + PNG (Figs. 3 and 5 of the chute paper).
* :mod:`scripts.plots`     -- *cmd* plotting (matplotlib, Agg backend).
* :mod:`scripts.compare`   -- *cmd* run profiles vs. reference CSV: error norms + overlays.
* :mod:`scripts.theory`    -- *cmd* 1-D shallow granular flow through a contraction.
* :mod:`scripts.shallow`   -- *cmd* width-averaged shallow granular model of the chute (FV).
* :mod:`scripts.shallowmap` -- *cmd* regime map (F0, b_c/b_0): theory, the model, DEM runs.
* :mod:`scripts.bridging`  -- *cmd* jam (bridge/arch) detection at an opening.

See ``scripts/README.md``.
"""

__all__ = [
    "dump", "foam", "grid", "averaging", "coarse", "steady",
    "profiles", "plots", "compare", "theory", "bridging", "tables", "shallow", "shallowmap",
]
