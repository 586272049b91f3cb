"""Atmosphere models over numpy arrays: exponential (Vallado Table 8-4), US Standard Atmosphere
1976, Harris-Priester, NRLMSISE-00 and any model by name (the factory the case files use).

Every function broadcasts its array arguments together (numpy rules) and returns arrays of the
broadcast shape; the loops run in C++ with the GIL released. SI units: heights in m (geodetic,
WGS-84), latitudes and longitudes in rad (east positive), densities in kg/m^3, number densities
in m^-3, temperatures in K, pressures in Pa. Instants are an ``Epoch`` plus ``seconds`` after it
(scalar or array).

>>> import numpy as np, satforge
>>> t0 = satforge.Epoch.parse("2024-03-01T00:00:00Z")
>>> out = satforge.atmosphere.nrlmsise00(t0, 0.0, np.linspace(100e3, 800e3, 8), 0.3, 1.0,
...                                      space_weather=satforge.atmosphere.SpaceWeather.default())
>>> out["density_with_anomalous_o"].shape
(8,)
"""
from __future__ import annotations

from typing import Dict, Optional, Sequence

import numpy as np

from ._core import _atmosphere as _impl

SpaceWeather = _impl.SpaceWeather
AtmosphereSettings = _impl.AtmosphereSettings
#: The model names of ``density`` (and of a case's ``environment.atmosphere``).
model_names = list(_impl.model_names)

__all__ = ["SpaceWeather", "AtmosphereSettings", "model_names", "exponential", "us1976", "harris_priester",
           "nrlmsise00", "density"]


_SCALARS = (int, float, np.floating, np.integer)


def _flat(*arrays):
    """The broadcast shape and each argument as a flat float64 array of that size (or of size 1)."""
    arrays = [np.asarray(a, dtype=np.float64) for a in arrays]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    flat = [a.reshape(1) if a.size == 1 else np.ascontiguousarray(np.broadcast_to(a, shape)).reshape(-1)
            for a in arrays]
    return shape, flat


def _shaped(result, shape):
    if isinstance(result, dict):
        return {k: v.reshape(shape) for k, v in result.items()}
    return result.reshape(shape)


def exponential(altitude) -> np.ndarray:
    """Vallado's exponential atmosphere (4th ed., Table 8-4): density [kg/m^3] at geodetic
    heights [m] (below 0 the first band, above 1000 km the last band continues)."""
    shape, (h,) = _flat(altitude)
    return _shaped(_impl._exponential(h), shape)


def us1976(altitude) -> Dict[str, np.ndarray]:
    """US Standard Atmosphere 1976 at geometric heights [m], 0 to 1000 km: dict of arrays
    ``temperature`` [K], ``pressure`` [Pa], ``density`` [kg/m^3], ``mean_molecular_weight``
    [kg/kmol] and the number densities ``n2``, ``o``, ``o2``, ``ar``, ``he``, ``h`` [m^-3] (NaN
    below 86 km, ``h`` NaN below 150 km, as the standard). DomainError outside 0..1000 km."""
    shape, (h,) = _flat(altitude)
    return _shaped(_impl._us1976(h), shape)


_PARAMETERS = ("rho0", "h0", "scale_height", "harris_priester_exponent")  # the models' own parameters


def density(model: str, epoch, seconds, altitude, latitude, longitude, *,
            space_weather: Optional[SpaceWeather] = None, **parameters) -> np.ndarray:
    """Density [kg/m^3] of any model by name (``model_names``), built by the same factory as a
    case's ``environment`` section: ``parameters`` are that section's keys (``rho0``, ``h0``,
    ``scale_height`` for simple_exponential, ``harris_priester_exponent``), ``space_weather`` the
    indices of the models that use them (default: the shipped file): for nrlmsise00 a CSSI source
    (``SpaceWeather.default()``, ``.file``, ``.constant``, ``.monthly``), for jb2008 its own
    (``SpaceWeather.jb2008(solfsmy, dtcfile)`` or ``SpaceWeather.jb2008_constant(Jb2008Indices)``;
    default: the shipped SOLFSMY.TXT and DTCFILE.TXT)."""
    settings = AtmosphereSettings()
    settings.model = model
    for key, value in parameters.items():
        if key not in _PARAMETERS:
            raise ValueError(f"density: unknown parameter '{key}': expected rho0, h0, scale_height or "
                             "harris_priester_exponent")
        setattr(settings, key, float(value))
    shape, flat = _flat(seconds, altitude, latitude, longitude)
    return _shaped(_impl._density(settings, space_weather, epoch, *flat), shape)


def harris_priester(epoch, seconds, altitude, latitude, longitude, exponent: float = 4.0) -> np.ndarray:
    """Harris-Priester (Montenbruck & Gill Table 3.8, mean solar activity, diurnal bulge lagging
    the Sun by 30 deg, cos^n(psi/2) with n = ``exponent``): density [kg/m^3]; 0 above 1000 km,
    DomainError below 100 km."""
    return density("harris_priester", epoch, seconds, altitude, latitude, longitude,
                   harris_priester_exponent=exponent)


def nrlmsise00(epoch, seconds, altitude, latitude, longitude, *, f107: float = 150.0, f107a: float = 150.0,
               ap: float = 4.0, ap_history: Optional[Sequence[float]] = None,
               space_weather: Optional[SpaceWeather] = None, use_ap_history: Optional[bool] = None,
               switches: Optional[Sequence[int]] = None, local_solar_time=np.nan) -> Dict[str, np.ndarray]:
    """NRLMSISE-00 (Picone et al. 2002) at every point: dict of arrays (of floats when every
    point argument is a Python or numpy scalar) ``he``, ``o``, ``n2``,
    ``o2``, ``ar``, ``h``, ``n``, ``anomalous_o`` [m^-3], ``density`` (GTD7, without anomalous
    oxygen) and ``density_with_anomalous_o`` (GTD7D, for drag) [kg/m^3],
    ``exospheric_temperature`` and ``temperature`` [K].

    Indices: constant ``f107`` (previous day), ``f107a`` (81-day centred mean) [sfu] and daily
    ``ap`` (or the 7-element ``ap_history``), or a ``space_weather`` source read at each instant
    (from a file with the 3-hourly Ap history unless ``use_ap_history=False``). ``switches``: the
    24 model switches (index 0 unused). ``local_solar_time`` [h]: NaN (default) for UT + longitude
    / 15 deg/h, the model's convention. Day of year and seconds of the day are UTC; the terms that
    depend only on the date and the indices are computed once per UTC day (per 3-hour interval
    with a history from a file) for all the points that share it."""
    history = None if ap_history is None else [float(a) for a in ap_history]
    flags = None if switches is None else [int(s) for s in switches]
    point = (seconds, altitude, latitude, longitude, local_solar_time)
    if all(isinstance(x, _SCALARS) for x in point):  # one point: floats, no arrays
        return _impl._nrlmsise00_point(epoch, *(float(x) for x in point), float(f107), float(f107a), float(ap),
                                       history, space_weather, use_ap_history, flags)
    shape, flat = _flat(*point)
    result = _impl._nrlmsise00(epoch, *flat, float(f107), float(f107a), float(ap), history, space_weather,
                               use_ap_history, flags)
    return _shaped(result, shape)
