"""Post-processing package of the CFD-DEM project.

Modules (each usable as a library; the ones marked *cmd* also as ``python -m cfddem.<name>``):

* :mod:`cfddem.dump`      -- streaming readers/writers for LIGGGHTS ``dump custom`` text files
  and particle VTK files (meshio).
* :mod:`cfddem.foam`      -- OpenFOAM fields through foamlib.
* :mod:`cfddem.grid`      -- the binning grid (chute-aligned axes, eq. 3 cells).
* :mod:`cfddem.averaging` -- eq. (3) time averages, depth, cross-sectional profiles, Froude number.
* :mod:`cfddem.coarse`    -- Gaussian coarse graining (MercuryDPM style).
* :mod:`cfddem.steady`    -- steady-state detection from particle count / mass-flux series.
* :mod:`cfddem.profiles`  -- *cmd* dumps -> profile CSV + PNG (Figs. 3 and 5 of the chute paper).
* :mod:`cfddem.plots`     -- *cmd* plotting (matplotlib, Agg backend).
* :mod:`cfddem.compare`   -- *cmd* run profiles vs. reference CSV: error norms + overlays.
* :mod:`cfddem.theory`    -- *cmd* 1-D shallow granular flow through a contraction.
* :mod:`cfddem.shallow`   -- *cmd* width-averaged shallow granular model of the chute (FV).
* :mod:`cfddem.shallowmap` -- *cmd* regime map (F0, b_c/b_0): theory, the model, DEM runs.
* :mod:`cfddem.bridging`  -- *cmd* jam (bridge/arch) detection at an opening.

See ``cfddem/README.md``.
"""

__all__ = [
    "dump", "foam", "grid", "averaging", "coarse", "steady",
    "profiles", "plots", "compare", "theory", "bridging", "tables", "shallow", "shallowmap",
]
