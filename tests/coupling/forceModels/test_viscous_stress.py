"""The viscous-stress force V_p rho_f nu lap(U) on a free sphere in a prescribed
shear flow U = (A (z - z_c)^2, 0, 0) (lap U = (2A, 0, 0) everywhere): with no
gravity and no other force the sphere, released at rest on the axis, gains
    v_x(t) = (rho_f/rho_p) nu 2A t
(cases/verification/settlingSphere in prescribedFluid mode, viscousStress the
only force; the column is refined so that the sphere's cell and its neighbours
lie two cells from every wall, where the discrete Laplacian of a quadratic is
exact)."""
from __future__ import annotations

import numpy as np
import pytest

from cfddem.foamcase import copy_case, run, set_entries, set_entry

D, RHO_P, RHO_F = 1e-3, 2500.0, 1000.0
W, H, NX, NZ = 0.01, 0.04, 5, 20             # 2 mm cells

# nu [m2/s], A [1/(m s)], void fraction model, end time [s], tolerance (relative)
TABLE = [
    (1e-6, 50.0, "centre", 0.05, 1e-3),
    (1e-5, 20.0, "divided", 0.05, 1e-3),
]


def write_shear_field(case, A):
    """0/U = (A (z - H/2)^2, 0, 0) at the cell centres of the 5 x 5 x 20 block
    (blockMesh numbers cells x fastest, then y, then z); zeroGradient walls."""
    dz = H / NZ
    zc = (np.arange(NZ) + 0.5) * dz
    ux = np.repeat(A * (zc - H / 2) ** 2, NX * NX)
    vals = "\n".join(f"({u:.17g} 0 0)" for u in ux)
    (case / "0/U").write_text(
        "FoamFile { version 2.0; format ascii; class volVectorField; object U; }\n"
        "dimensions [0 1 -1 0 0 0 0];\n"
        f"internalField nonuniform List<vector> {len(ux)}\n(\n{vals}\n);\n"
        "boundaryField { walls { type zeroGradient; } }\n")


@pytest.mark.parametrize("row", TABLE, ids=[f"nu{r[0]}-A{r[1]}-{r[2]}" for r in TABLE])
def test_sphere_gains_the_viscous_force(tmp_path, row):
    nu, A, model, t_end, tol = row
    case = copy_case("verification/settlingSphere", tmp_path)
    cp = "constant/couplingProperties"
    set_entry(case, cp, "formulation", "A")
    set_entry(case, cp, "voidFractionModel", model)
    set_entry(case, cp, "forceModels", "{ viscous { type viscousStress; } }")
    set_entry(case, cp, "dem/variables/dp", D)
    set_entry(case, cp, "dem/variables/rhop", RHO_P)
    set_entry(case, "constant/transportProperties", "rho", RHO_F)
    set_entry(case, "constant/transportProperties", "nu", nu)
    set_entry(case, "constant/g", "value", "(0 0 0)")
    set_entry(case, "system/controlDict", "endTime", t_end)
    set_entry(case, "system/controlDict", "writeInterval", t_end)
    bm = case / "system/blockMeshDict"
    bm.write_text(bm.read_text().replace("(2 2 8)", f"({NX} {NX} {NZ})"))
    set_entries(case, "system/blockMeshDict", {"W": W, "H": H})
    # release at the column's centre, printing x-velocity instead of z
    dem = case / "dem/in.liggghts"
    text = dem.read_text().replace("$(v_mesh_zmax-2*v_dp)", "$(0.5*(v_mesh_zmin+v_mesh_zmax))")
    text = text.replace("variable vz equal vz[1]", "variable vz equal vx[1]")
    dem.write_text(text)
    write_shear_field(case, A)
    run(["./Allrun"], cwd=case)

    t, vx, z = np.loadtxt(case / "dem/out/particle.txt", unpack=True)
    expected = RHO_F / RHO_P * nu * 2 * A * t
    late = t > 0.2 * t_end
    err = np.max(np.abs(vx[late] - expected[late]) / expected[late])
    print(f"nu {nu} A {A} {model}: v_x(t_end) {vx[-1]:.6e} expected {expected[-1]:.6e}, "
          f"max relative error {err:.2e}; z drift {z.max() - z.min():.2e} m")
    assert err < tol
    assert z.max() - z.min() < 1e-9, "no force but the x-directed one may act"
