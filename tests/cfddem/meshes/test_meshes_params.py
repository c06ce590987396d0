"""Bad parameters fail early with a ValueError that names the parameter (no OpenFOAM needed)."""
from __future__ import annotations

import math

import pytest

from cfddem.closures import G
from cfddem.meshes import Chute, Constriction, params
from cfddem.meshes.params import coerce

# (family, parameters, name the message must start with)
BAD = [
    (Chute, dict(exit_ratio=1.0), "exit_ratio"),              # b_c = b_0
    (Chute, dict(exit_ratio=1.3), "exit_ratio"),              # b_c > b_0
    (Chute, dict(exit_ratio=0.005), "exit_ratio"),            # b_c < d_p
    (Chute, dict(length=-0.7), "length"),
    (Chute, dict(width=0.0), "width"),
    (Chute, dict(height=-1e-3), "height"),
    (Chute, dict(height=5e-4), "height"),                     # lower than a particle
    (Chute, dict(contraction_length=-0.2), "contraction_length"),
    (Chute, dict(contraction_length=0.8), "contraction_length"),
    (Chute, dict(contraction_start=0.6), "contraction_start"),  # ends past the outlet
    (Chute, dict(contraction_start=-0.1), "contraction_start"),
    (Chute, dict(gate_height=0.02), "gate_height"),           # above the lid
    (Chute, dict(gate_height=5e-4), "gate_height"),           # smaller than a particle
    (Chute, dict(inclination=95.0), "inclination"),
    (Chute, dict(inclination=math.nan), "inclination"),
    (Chute, dict(d_p=-1e-3), "d_p"),
    (Chute, dict(cell_to_particle=0.5), "cell_to_particle"),
    (Constriction, dict(cell_to_particle=0.1), "cell_to_particle"),  # below d_p/5
    (Constriction, dict(opening=0.003), "opening"),           # w < d_p = 4 mm
    (Constriction, dict(opening_to_particle=1.0), "opening"),  # w = d_p
    (Constriction, dict(opening=0.2), "opening"),             # w > W
    (Constriction, dict(opening=0.02, opening_to_particle=3.0), "opening_to_particle"),
    (Constriction, dict(width=-0.1), "width"),
    (Constriction, dict(upstream_length=0.0), "upstream_length"),
    (Constriction, dict(downstream_length=-0.01), "downstream_length"),
    (Constriction, dict(taper_angle=0.0), "taper_angle"),
    (Constriction, dict(taper_angle=120.0), "taper_angle"),
    (Constriction, dict(taper_angle=90.0, downstream_length=0.0), "downstream_length"),
    (Constriction, dict(dimension=1), "dimension"),
    (Constriction, dict(thickness=0.002), "thickness"),       # slab thinner than a particle
    (Constriction, dict(front_back="cyclic"), "front_back"),
    (Constriction, dict(dimension=3, front_back="empty"), "front_back"),
]


@pytest.mark.parametrize("family, kw, name", BAD,
                         ids=[f"{f.__name__}-{'-'.join(f'{k}={v}' for k, v in kw.items())}"
                              for f, kw, _ in BAD])
def test_bad_parameters_name_the_parameter(family, kw, name):
    with pytest.raises(ValueError, match=rf"^{name}: "):
        family(**kw)


def test_presets_are_valid_and_follow_the_paper():
    dry, wet = params("chute-dry"), params("chute-wet")
    # Table 1: (x, y, z) = (13, 1.8, 70) cm with x across, y normal to the bed, z streamwise
    assert (dry.width, dry.height, dry.length) == (0.13, 0.018, 0.70)
    assert dry.exit_width == pytest.approx(0.38 * 0.13) and dry.contraction_length == 0.204
    assert dry.gate_height == 0.011 and dry.inclination == 19.0 and dry.d_p == 1e-3
    assert (wet.width, wet.height, wet.length) == (0.06, 0.018, 0.32)
    assert wet.exit_width == pytest.approx(0.025, rel=1e-3)
    assert dry.gravity() == pytest.approx((0.0, -G * math.cos(math.radians(19)),
                                           G * math.sin(math.radians(19))))


def test_opening_ratio_is_the_sweep_parameter():
    p = Constriction(d_p=6e-3, opening_to_particle=3.0)
    assert p.opening == pytest.approx(0.018) and p.opening_to_particle == pytest.approx(3.0)
    assert Constriction(d_p=8e-3, opening=0.024).opening_to_particle == pytest.approx(3.0)


def test_command_line_values():
    assert coerce(Chute, {"lid": "no", "gate_height": "none", "length": "0.5"}) == \
        {"lid": False, "gate_height": None, "length": 0.5}
    with pytest.raises(ValueError, match="^lenght: unknown parameter"):
        coerce(Chute, {"lenght": "1"})
    with pytest.raises(ValueError, match="^length: expected a number"):
        coerce(Chute, {"length": "long"})
    with pytest.raises(ValueError, match="^geometry: unknown name"):
        params("hopper")


def test_constriction_allows_cells_smaller_than_particles():
    """The big-particle void fraction needs cells smaller than the particles (bridging scenes);
    the chute (point-particle kernels) still refuses them."""
    c = Constriction(d_p=4e-3, cell_to_particle=0.5)
    assert c.cell_size == pytest.approx(2e-3)
    with pytest.raises(ValueError, match="^cell_to_particle"):
        Chute(cell_to_particle=0.5)
