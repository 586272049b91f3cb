"""The one numpy helper of the bindings (bindings/src/numpy_arrays.hpp): rows of 3 or 6 values as
(W,) or (N, W), inputs of size 1 or N broadcast, a float for scalar inputs, and one message form
for a wrong shape."""
import numpy as np
import pytest

import satforge

# a 500 km circular orbit state, GCRF [m, m/s] (v = sqrt(GM / r), the circular speed)
R = 6878137.0
STATE = np.array([R, 0.0, 0.0, 0.0, np.sqrt(3.986004415e14 / R), 0.0])


def test_rows_keep_the_input_shape_and_name_a_wrong_one():
    one = satforge.cartesian_to_keplerian(STATE)
    many = satforge.cartesian_to_keplerian(np.vstack([STATE, STATE]))
    assert one.shape == (6,) and many.shape == (2, 6)
    np.testing.assert_array_equal(many[1], one)
    with pytest.raises(ValueError, match=r"expected an array of shape \(6,\) or \(N, 6\), got shape \(2, 5\)"):
        satforge.cartesian_to_keplerian(np.zeros((2, 5)))
    with pytest.raises(ValueError, match=r"expected an array of shape \(3,\) or \(N, 3\), got shape \(4,\)"):
        satforge.itrf_to_geodetic(np.zeros(4))
    with pytest.raises(ValueError, match=r"state: expected a state .* of shape \(6,\) \[m, m/s\], got shape \(5,\)"):
        satforge.propagate_numerical(satforge.Epoch.parse("2023-03-21T00:00:00Z"), STATE[:5], np.array([0.0, 60.0]))


def test_one_sun_row_serves_every_satellite_row_and_one_row_gives_a_float():
    sun = np.array([1.496e11, 0.0, 0.0])
    behind = np.array([-R, 0.0, 0.0])  # on the night side, in the umbra: fraction 0
    assert satforge.conical_shadow(behind, sun) == 0.0 and isinstance(satforge.conical_shadow(behind, sun), float)
    both = satforge.conical_shadow(np.vstack([behind, -behind]), sun)
    np.testing.assert_array_equal(both, [0.0, 1.0])  # the day side is lit: 1
    with pytest.raises(ValueError, match="r_sun: 2 rows for 3 satellite rows"):
        satforge.conical_shadow(np.zeros((3, 3)) + behind, np.vstack([sun, sun]))


def test_inputs_of_size_one_or_n_broadcast_to_the_shape_of_the_first_array():
    idx = satforge.Jb2008Indices(150.0, 150.0, 150.0, 150.0, 150.0, 150.0, 150.0, 150.0)
    heights = np.array([[400e3, 500e3, 600e3], [300e3, 350e3, 450e3]])
    grid = satforge.jb2008_density(55000.0, 0.0, 0.0, 0.0, 0.0, heights, idx)
    assert grid.shape == (2, 3)
    # each element is the scalar evaluation of its point (a float for scalar inputs)
    point = satforge.jb2008_density(55000.0, 0.0, 0.0, 0.0, 0.0, 350e3, idx)
    assert isinstance(point, float) and grid[1, 1] == point
    with pytest.raises(ValueError, match=r"jb2008: altitude has 6 values, the other arrays 2 \(give one value or one per point\)"):
        satforge.jb2008_density(55000.0, 0.0, 0.0, 0.0, np.zeros(2), heights, idx)
