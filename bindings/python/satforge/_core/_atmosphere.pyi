"""
Atmosphere models over numpy arrays (use satforge.atmosphere)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import satforge._core
import typing
__all__: list[str] = ['AtmosphereSettings', 'SpaceWeather', 'model_names']
class SpaceWeather:
    """
    A source of daily solar and geomagnetic indices (F10.7, its 81-day centred mean, Ap and the
    3-hourly ap), as a case file's environment.space_weather, or JB2008's own indices (jb2008,
    jb2008_constant: only density('jb2008', ...) and jb2008 drag read them). Build it with one of
    the static methods; a file is read once, when the source is made.
    """
    @staticmethod
    def constant(f107: typing.SupportsFloat | typing.SupportsIndex = 150.0, f107a: typing.SupportsFloat | typing.SupportsIndex = 150.0, ap: typing.SupportsFloat | typing.SupportsIndex = 15.0) -> SpaceWeather:
        """
        The same indices every day: F10.7 [sfu], its 81-day centred mean [sfu], daily Ap.
        """
    @staticmethod
    def default(fallback_to_predictions: bool = False, predicted_ap: typing.SupportsFloat | typing.SupportsIndex | None = None) -> SpaceWeather:
        """
        The shipped CelesTrak SW-All.csv; past its daily rows optionally its monthly predictions
        (predicted_ap: their Ap, which the file leaves blank).
        """
    @staticmethod
    def file(path: str, fallback_to_predictions: bool = False, predicted_ap: typing.SupportsFloat | typing.SupportsIndex | None = None) -> SpaceWeather:
        """
        A CelesTrak SW-All.csv or CSSI SpaceWeather-All v1.2 text file (recognised from its first line).
        """
    @staticmethod
    def jb2008(solfsmy: str = 'default', dtcfile: str = 'default') -> SpaceWeather:
        """
        JB2008's own indices (only density('jb2008', ...) and drag with jb2008 read them): the
        SOLFSMY.TXT and DTCFILE.TXT files, 'default' the shipped data/space_weather ones, as a
        case's environment.space_weather: {jb2008: {solfsmy: ..., dtcfile: ...}}.
        """
    @staticmethod
    def jb2008_constant(indices: satforge._core.Jb2008Indices) -> SpaceWeather:
        """
        Constant JB2008 indices (a Jb2008Indices) at every instant, as a case's
        environment.space_weather: {jb2008: {constant: {f10: ..., ...}}}.
        """
    @staticmethod
    def monthly(f107_by_year: collections.abc.Mapping[typing.SupportsInt | typing.SupportsIndex, typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(12)"]], ap: typing.SupportsFloat | typing.SupportsIndex = 15.0) -> SpaceWeather:
        """
        The mission-study form: {year: [12 monthly mean F10.7 values]} for consecutive years and a
        constant Ap.
        """
    def __repr__(self) -> str:
        ...
    def day(self, epoch: satforge._core.Epoch) -> dict:
        """
        Indices of the UTC day of `epoch` (dict); ValueError naming the date outside the data.
        """
    def nrlmsise00_indices(self, epoch: satforge._core.Epoch) -> dict:
        """
        NRLMSISE-00 inputs at `epoch`: previous-day F10.7, centred 81-day mean, daily Ap and the
        7-element 3-hourly Ap history.
        """
class AtmosphereSettings:
    """
    An atmosphere model and its parameters, as a case
    file's environment.atmosphere: model (one of model_names), rho0 [kg/m^3], h0 [m] and scale_height
    [m] of simple_exponential, harris_priester_exponent (cos^n, default 4).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Every attribute may be given by keyword: model, rho0, h0, scale_height, harris_priester_exponent.
        """
    def __repr__(self) -> str:
        ...
    @property
    def h0(self) -> float:
        """
        simple_exponential: reference height [m].
        """
    @h0.setter
    def h0(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def harris_priester_exponent(self) -> float:
        """
        harris_priester: the cosine exponent n.
        """
    @harris_priester_exponent.setter
    def harris_priester_exponent(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def model(self) -> str:
        """
        The model's name, one of model_names.
        """
    @model.setter
    def model(self, arg1: str) -> None:
        ...
    @property
    def rho0(self) -> float:
        """
        simple_exponential: density at h0 [kg/m^3].
        """
    @rho0.setter
    def rho0(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def scale_height(self) -> float:
        """
        simple_exponential: [m].
        """
    @scale_height.setter
    def scale_height(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
def _density(settings: AtmosphereSettings, space_weather: SpaceWeather, epoch: satforge._core.Epoch, seconds: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], altitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], latitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], longitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    ...
def _exponential(altitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    ...
def _nrlmsise00(epoch: satforge._core.Epoch, seconds: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], altitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], latitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], longitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], local_solar_time: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], f107: typing.SupportsFloat | typing.SupportsIndex, f107a: typing.SupportsFloat | typing.SupportsIndex, ap: typing.SupportsFloat | typing.SupportsIndex, ap_history: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] | None, space_weather: SpaceWeather, use_ap_history: bool | None, switches: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] | None) -> dict:
    ...
def _nrlmsise00_point(epoch: satforge._core.Epoch, seconds: typing.SupportsFloat | typing.SupportsIndex, altitude: typing.SupportsFloat | typing.SupportsIndex, latitude: typing.SupportsFloat | typing.SupportsIndex, longitude: typing.SupportsFloat | typing.SupportsIndex, local_solar_time: typing.SupportsFloat | typing.SupportsIndex, f107: typing.SupportsFloat | typing.SupportsIndex, f107a: typing.SupportsFloat | typing.SupportsIndex, ap: typing.SupportsFloat | typing.SupportsIndex, ap_history: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] | None, space_weather: SpaceWeather, use_ap_history: bool | None, switches: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] | None) -> dict:
    ...
def _us1976(altitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> dict:
    ...
model_names: list = ['exponential', 'simple_exponential', 'us1976', 'harris_priester', 'nrlmsise00', 'jb2008']
