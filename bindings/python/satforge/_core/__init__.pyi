"""
satforge core module (C++17): time, frames, elements, propagation, case runs
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
from . import _atmosphere
__all__: list[str] = ['BrouwerLyddaneModel', 'BrouwerMeanElements', 'BrouwerMeanIterationSettings', 'CIRCULAR_ECCENTRICITY_THRESHOLD', 'CaseSettings', 'DomainError', 'EQUATORIAL_INCLINATION_THRESHOLD', 'EnvironmentSettings', 'EopTable', 'EopValues', 'Epoch', 'EquinoctialElements', 'EventSettings', 'ForceSettings', 'Frame', 'FrozenOrbit', 'GravitySettings', 'InvalidInputError', 'Jb2008Atmosphere', 'Jb2008Indices', 'JplEphemeris', 'KeplerPropagator', 'KeplerianElements', 'LocalFrame', 'MassProperties', 'MeteoroidEnvironment', 'ModifiedEquinoctialElements', 'Omm', 'Panel', 'PanelLoad', 'PropagationError', 'PropagationSettings', 'RepeatGroundTrack', 'SECONDS_PER_JULIAN_YEAR', 'Sgp4', 'Sgp4Batch', 'Sgp4Gravity', 'Sgp4Status', 'SpacecraftSettings', 'SrpSettings', 'TimeScale', 'Tle', 'TorqueStatistics', 'UnloadingSizing', 'WalkerSatellite', 'WheelSizing', 'WorstCaseBudget', 'WorstCaseTorque', 'aerodynamic_load', 'apoapsis_radius', 'atomic_oxygen_exposure', 'atomic_oxygen_flux', 'bdot_detumbling_time', 'beta_angle', 'beta_angle_history', 'box_panels', 'brouwer_from_kozai_mean_motion', 'brouwer_mean_to_osculating', 'brouwer_mean_to_state', 'brouwer_secular_advance', 'cartesian_to_equinoctial', 'cartesian_to_keplerian', 'cartesian_to_modified_equinoctial', 'conical_shadow', 'cour_palais_critical_diameter', 'cour_palais_penetration_depth', 'critical_inclination', 'cylindrical_shadow', 'data_directory', 'earth_angular_velocity', 'earth_rotation_angle', 'eccentric_to_mean', 'eccentric_to_true', 'eclipse_fraction_circular', 'eme2000_to_gcrf', 'equinoctial_to_cartesian', 'equinoctial_to_keplerian', 'erosion_materials', 'expected_impacts', 'format_omm_xml', 'format_tles', 'from_local_relative', 'frozen_orbit_j2_j3', 'gcrf_to_eme2000', 'gcrf_to_eme2000_matrix', 'gcrf_to_itrf', 'gcrf_to_itrf_matrix', 'gcrf_to_teme', 'geodetic_to_itrf', 'gravity_gradient_torque', 'gravity_gradient_worst_case', 'ground_track', 'grun_flux', 'hyperbolic_to_mean', 'hyperbolic_to_true', 'inertial_to_local_matrix', 'itrf_to_gcrf', 'itrf_to_gcrf_matrix', 'itrf_to_geodetic', 'itrf_to_ned_matrix', 'itrf_to_teme', 'jb2008', 'jb2008_density', 'keplerian_to_cartesian', 'keplerian_to_equinoctial', 'keplerian_to_modified_equinoctial', 'kozai_from_brouwer_mean_motion', 'load_case', 'load_case_text', 'local_frame_angular_velocity', 'local_time_of_ascending_node', 'magnetic_torque', 'magnetorquer_dipole', 'make_mass_properties', 'make_panel', 'mean_motion', 'mean_to_true', 'meteoroid_environment', 'modified_equinoctial_to_cartesian', 'modified_equinoctial_to_keplerian', 'moon_ecliptic_meeus', 'moon_position_low_precision', 'moon_position_meeus', 'nasa91_flux', 'orbital_period', 'osculating_to_brouwer_mean', 'parabolic_to_mean', 'parabolic_to_true', 'parse_omm_kvn', 'parse_omm_xml', 'parse_tle', 'parse_tles', 'particle_kinetic_energy', 'penumbra_g', 'periapsis_radius', 'probability_of_no_impact', 'propagate_case', 'propagate_kepler', 'propagate_numerical', 'raan_from_local_time_of_ascending_node', 'read_omm_file', 'read_tle_file', 'render_case_report', 'repeat_ground_tracks', 'rotation_matrix', 'run_case', 'run_case_settings', 'run_case_text', 'rv2coe_auxiliary_angles', 'set_data_directory', 'size_momentum_unloading', 'size_reaction_wheel', 'solar_radiation_load', 'solve_kepler_elliptic', 'solve_kepler_hyperbolic', 'solve_kepler_parabolic', 'solve_repeat_ground_track', 'specific_energy', 'sphere_diameter', 'sphere_mass', 'state_to_brouwer_mean', 'sun_position_low_precision', 'sun_right_ascension', 'sun_synchronous_inclination', 'sun_synchronous_node_rate', 'sun_synchronous_semi_major_axis', 'teme_to_gcrf', 'teme_to_itrf', 'teme_to_itrf_matrix', 'tle_checksum', 'to_local_relative', 'torque_history', 'torque_statistics', 'transform', 'true_to_eccentric', 'true_to_hyperbolic', 'true_to_mean', 'true_to_parabolic', 'umbra_g', 'validate_case', 'walker_constellation', 'worst_case_torques']
class InvalidInputError(ValueError):
    """
    Bad arguments or a bad case file: the message names file:line:column, key, value and what was expected.
    """
class DomainError(ValueError):
    """
    Mathematics outside a model's validity (e.g. Kepler's equation for e < 0).
    """
class PropagationError(RuntimeError):
    """
    Numerical failure of an integrator or an iteration, with its context (time, flag, message).
    """
class TimeScale:
    """
    Time scales an Epoch converts between. Wherever a scale is expected, its name ("UTC", "tt", ...) is accepted too.
    
    Members:
    
      UTC : Coordinated Universal Time (with leap seconds)
    
      TAI : International Atomic Time
    
      TT : Terrestrial Time = TAI + 32.184 s
    
      GPS : GPS time = TAI - 19 s
    
      TDB : Barycentric Dynamical Time (geocentre)
    
      UT1 : UT1 = UTC + (UT1-UTC) from the EOP
    """
    GPS: typing.ClassVar[TimeScale]
    TAI: typing.ClassVar[TimeScale]
    TDB: typing.ClassVar[TimeScale]
    TT: typing.ClassVar[TimeScale]
    UT1: typing.ClassVar[TimeScale]
    UTC: typing.ClassVar[TimeScale]
    __members__: typing.ClassVar[dict[str, TimeScale]]
    @typing.overload
    def __eq__(self, other: TimeScale) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    @typing.overload
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @typing.overload
    def __init__(self, name: str) -> None:
        """
        The scale named `name` (case-insensitive); ValueError for an unknown name.
        """
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: TimeScale) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Epoch:
    """
    An instant of time (TAI seconds since 2000-01-01T12:00:00 TAI, held
    as whole seconds plus a fraction: sub-nanosecond over centuries). Leap seconds from ERFA.
    
    Epoch("2004-04-06T07:51:28.386009Z") parses ISO 8601 (see Epoch.parse). Adding or subtracting
    a float adds seconds; subtracting two epochs gives seconds.
    """
    @staticmethod
    def from_calendar(year: typing.SupportsInt | typing.SupportsIndex, month: typing.SupportsInt | typing.SupportsIndex, day: typing.SupportsInt | typing.SupportsIndex, hour: typing.SupportsInt | typing.SupportsIndex = 0, minute: typing.SupportsInt | typing.SupportsIndex = 0, second: typing.SupportsFloat | typing.SupportsIndex = 0.0, scale: str | TimeScale = TimeScale.UTC, ut1_minus_utc: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Epoch:
        """
        From a calendar date and time of day in `scale` (second in s, may be 60.x in a UTC leap second; ut1_minus_utc [s] for scale UT1). ValueError for an invalid date.
        """
    @staticmethod
    def from_julian_date(jd1: typing.SupportsFloat | typing.SupportsIndex, jd2: typing.SupportsFloat | typing.SupportsIndex, scale: str | TimeScale, ut1_minus_utc: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Epoch:
        """
        From a two-part Julian date [days] in `scale` (UTC: ERFA's quasi-JD).
        """
    @staticmethod
    def from_mjd(mjd: typing.SupportsFloat | typing.SupportsIndex, scale: str | TimeScale, ut1_minus_utc: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Epoch:
        """
        From a Modified Julian Date [days] (JD - 2400000.5) in `scale`.
        """
    @staticmethod
    def j2000() -> Epoch:
        """
        J2000.0 = 2000-01-01T12:00:00 TT.
        """
    @staticmethod
    def parse(text: str) -> Epoch:
        """
        Parses ISO 8601: YYYY-MM-DD or YYYY-DDD, optionally T (or a space) and hh:mm[:ss[.f]], then Z, a UTC offset +hh:mm, or a space and a scale name (' TT'). No suffix means UTC. ValueError names the text and the position of the first bad character.
        """
    def __add__(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> Epoch:
        ...
    def __eq__(self, arg0: Epoch) -> bool:
        ...
    def __ge__(self, arg0: Epoch) -> bool:
        ...
    def __getstate__(self) -> tuple[int, float]:
        ...
    def __gt__(self, arg0: Epoch) -> bool:
        ...
    def __hash__(self) -> int:
        ...
    @typing.overload
    def __init__(self) -> None:
        """
        2000-01-01T12:00:00 TAI.
        """
    @typing.overload
    def __init__(self, text: str) -> None:
        """
        Parses ISO-8601 text (see Epoch.parse).
        """
    def __le__(self, arg0: Epoch) -> bool:
        ...
    def __lt__(self, arg0: Epoch) -> bool:
        ...
    def __ne__(self, arg0: Epoch) -> bool:
        ...
    def __radd__(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> Epoch:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def __str__(self) -> str:
        ...
    @typing.overload
    def __sub__(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> Epoch:
        ...
    @typing.overload
    def __sub__(self, arg0: Epoch) -> float:
        ...
    def julian_centuries_tt(self) -> float:
        """
        Julian centuries of TT since J2000.0.
        """
    def tai_minus_utc(self) -> float:
        """
        TAI - UTC [s] at this instant.
        """
    def to_calendar(self, scale: str | TimeScale = TimeScale.UTC, ut1_minus_utc: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> tuple[int, int, int, int, int, float]:
        """
        (year, month, day, hour, minute, second) in `scale`; second [s] reaches 60.x in a leap second.
        """
    def to_iso8601(self, scale: str | TimeScale = TimeScale.UTC, decimals: typing.SupportsInt | typing.SupportsIndex = 3, ut1_minus_utc: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> str:
        """
        ISO-8601 text with `decimals` (0..12) digits of the second: 'Z' suffix for UTC, else a space and the scale name.
        """
    def to_julian_date(self, scale: str | TimeScale, ut1_minus_utc: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> tuple[float, float]:
        """
        Two-part Julian date (jd1, jd2) [days] in `scale`.
        """
    def to_mjd(self, scale: str | TimeScale = TimeScale.UTC, ut1_minus_utc: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
        """
        Modified Julian Date [days] in `scale` (one float: ~1e-5 s resolution).
        """
    @property
    def iso(self) -> str:
        """
        UTC ISO-8601 text with 9 decimals (nanoseconds).
        """
    @property
    def tai_seconds(self) -> float:
        """
        Seconds since 2000-01-01T12:00:00 TAI as one float.
        """
class EopValues:
    """
    Earth orientation parameters at one instant (SI units). All zero means no EOP (UT1 = UTC, no polar motion).
    """
    def __init__(self, ut1_minus_utc: typing.SupportsFloat | typing.SupportsIndex = 0.0, lod: typing.SupportsFloat | typing.SupportsIndex = 0.0, x_pole: typing.SupportsFloat | typing.SupportsIndex = 0.0, y_pole: typing.SupportsFloat | typing.SupportsIndex = 0.0, dx: typing.SupportsFloat | typing.SupportsIndex = 0.0, dy: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        UT1-UTC [s], excess length of day [s], polar motion x_p, y_p [rad], CIP offsets dX, dY [rad].
        """
    def __repr__(self) -> str:
        ...
    @property
    def dx(self) -> float:
        """
        CIP offset dX wrt IAU 2006/2000A [rad]
        """
    @dx.setter
    def dx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dy(self) -> float:
        """
        CIP offset dY wrt IAU 2006/2000A [rad]
        """
    @dy.setter
    def dy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lod(self) -> float:
        """
        excess length of day [s]
        """
    @lod.setter
    def lod(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ut1_minus_utc(self) -> float:
        """
        UT1 - UTC [s]
        """
    @ut1_minus_utc.setter
    def ut1_minus_utc(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x_pole(self) -> float:
        """
        polar motion x_p [rad]
        """
    @x_pole.setter
    def x_pole(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y_pole(self) -> float:
        """
        polar motion y_p [rad]
        """
    @y_pole.setter
    def y_pole(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class EopTable:
    """
    Daily Earth orientation parameters, interpolated linearly in UTC (UT1-UTC through UT1-TAI, so correct across leap seconds). An empty table (EopTable()) gives zeros.
    """
    @staticmethod
    def load(path: str) -> EopTable:
        """
        Reads a CelesTrak EOP-All.csv or an IERS finals2000A file (format detected). ValueError naming the file and line on bad content.
        """
    @staticmethod
    def load_default() -> EopTable:
        """
        Loads data_directory()/eop/EOP-All.csv.
        """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        ...
    def at(self, epoch: Epoch) -> EopValues:
        """
        EopValues at `epoch`; ValueError naming the file and the date outside the table.
        """
    def empty(self) -> bool:
        """
        True when the table has no rows.
        """
    @property
    def first_mjd(self) -> float:
        """
        UTC MJD of the first row [days].
        """
    @property
    def last_mjd(self) -> float:
        """
        UTC MJD of the last row [days].
        """
    @property
    def source(self) -> str:
        """
        The file the table was read from.
        """
class Frame:
    """
    Reference frames: GCRF, EME2000 (J2000), ITRF (ECEF), TEME. Wherever a frame is expected its name is accepted too ('gcrf', 'j2000', 'ecef', ...).
    
    Members:
    
      GCRF : Geocentric Celestial Reference Frame
    
      EME2000 : mean equator and equinox of J2000.0 (GCRF + frame bias)
    
      ITRF : International Terrestrial Reference Frame (IAU 2006/2000A, CIO based)
    
      TEME : True Equator Mean Equinox (SGP4 output)
    """
    EME2000: typing.ClassVar[Frame]
    GCRF: typing.ClassVar[Frame]
    ITRF: typing.ClassVar[Frame]
    TEME: typing.ClassVar[Frame]
    __members__: typing.ClassVar[dict[str, Frame]]
    @typing.overload
    def __eq__(self, other: Frame) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    @typing.overload
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @typing.overload
    def __init__(self, name: str) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Frame) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class LocalFrame:
    """
    Local orbital frames: RSW (= LVLH, Orekit's), LVLH_CCSDS, VNC.
    
    Members:
    
      RSW : R = r/|r|, W = h/|h|, S = W x R
    
      LVLH : X = r/|r|, Z = h/|h| (Orekit LVLH, same axes as RSW)
    
      LVLH_CCSDS : Z = -r/|r|, Y = -h/|h|, X = Y x Z
    
      VNC : V = v/|v|, N = h/|h|, C = V x N
    """
    LVLH: typing.ClassVar[LocalFrame]
    LVLH_CCSDS: typing.ClassVar[LocalFrame]
    RSW: typing.ClassVar[LocalFrame]
    VNC: typing.ClassVar[LocalFrame]
    __members__: typing.ClassVar[dict[str, LocalFrame]]
    @typing.overload
    def __eq__(self, other: LocalFrame) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    @typing.overload
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @typing.overload
    def __init__(self, name: str) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: LocalFrame) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class KeplerianElements:
    """
    Classical orbital elements of any conic (Vallado 4th ed., section 2.4). Lengths in m, angles in rad. For circular/equatorial orbits see cartesian_to_keplerian.
    """
    @staticmethod
    def from_semi_major_axis(a: typing.SupportsFloat | typing.SupportsIndex, e: typing.SupportsFloat | typing.SupportsIndex, i: typing.SupportsFloat | typing.SupportsIndex, raan: typing.SupportsFloat | typing.SupportsIndex, argp: typing.SupportsFloat | typing.SupportsIndex, nu: typing.SupportsFloat | typing.SupportsIndex) -> KeplerianElements:
        """
        Elements from a [m] (a > 0 for e < 1, a < 0 for e > 1; e = 1 is rejected), angles [rad].
        """
    @staticmethod
    def from_state(state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> KeplerianElements:
        """
        Elements of a state [x, y, z, vx, vy, vz] (m, m/s). gm: gravitational parameter [m^3/s^2] (default: EGM96 Earth, 3.986004415e14).
        """
    def __init__(self, semi_latus_rectum: typing.SupportsFloat | typing.SupportsIndex, eccentricity: typing.SupportsFloat | typing.SupportsIndex, inclination: typing.SupportsFloat | typing.SupportsIndex, raan: typing.SupportsFloat | typing.SupportsIndex, argument_of_periapsis: typing.SupportsFloat | typing.SupportsIndex, true_anomaly: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Elements from p [m], e [-], i, raan, argp, nu [rad].
        """
    def __repr__(self) -> str:
        ...
    def to_array(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [p, e, i, raan, argp, nu] as a (6,) array (m, -, rad).
        """
    def to_state(self, gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> numpy.typing.NDArray[numpy.float64]:
        """
        The state [m, m/s] as a (6,) array. gm: gravitational parameter [m^3/s^2] (default: EGM96 Earth, 3.986004415e14).
        """
    @property
    def argument_of_periapsis(self) -> float:
        """
        omega [rad]
        """
    @argument_of_periapsis.setter
    def argument_of_periapsis(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def eccentricity(self) -> float:
        """
        e [-]
        """
    @eccentricity.setter
    def eccentricity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inclination(self) -> float:
        """
        i [rad]
        """
    @inclination.setter
    def inclination(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def raan(self) -> float:
        """
        right ascension of the ascending node [rad]
        """
    @raan.setter
    def raan(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def semi_latus_rectum(self) -> float:
        """
        p [m]
        """
    @semi_latus_rectum.setter
    def semi_latus_rectum(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def semi_major_axis(self) -> float:
        """
        a = p / (1 - e^2) [m]: negative for hyperbolas, inf for a parabola
        """
    @property
    def true_anomaly(self) -> float:
        """
        nu [rad]
        """
    @true_anomaly.setter
    def true_anomaly(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class EquinoctialElements:
    """
    Classical equinoctial elements (Broucke & Cefola 1972), ellipses: a [m], h, k, p, q [-], mean longitude [rad], retrograde factor +1/-1.
    """
    def __init__(self, semi_major_axis: typing.SupportsFloat | typing.SupportsIndex, h: typing.SupportsFloat | typing.SupportsIndex, k: typing.SupportsFloat | typing.SupportsIndex, p: typing.SupportsFloat | typing.SupportsIndex, q: typing.SupportsFloat | typing.SupportsIndex, mean_longitude: typing.SupportsFloat | typing.SupportsIndex, retrograde_factor: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        ...
    @property
    def h(self) -> float:
        """
        e sin(omega + I Omega)
        """
    @h.setter
    def h(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k(self) -> float:
        """
        e cos(omega + I Omega)
        """
    @k.setter
    def k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_longitude(self) -> float:
        """
        lambda = M + omega + I Omega [rad]
        """
    @mean_longitude.setter
    def mean_longitude(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p(self) -> float:
        """
        tan^I(i/2) sin Omega
        """
    @p.setter
    def p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q(self) -> float:
        """
        tan^I(i/2) cos Omega
        """
    @q.setter
    def q(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def retrograde_factor(self) -> int:
        """
        I: +1 direct, -1 retrograde
        """
    @retrograde_factor.setter
    def retrograde_factor(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def semi_major_axis(self) -> float:
        """
        a [m]
        """
    @semi_major_axis.setter
    def semi_major_axis(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ModifiedEquinoctialElements:
    """
    Modified equinoctial elements (Walker, Ireland & Owens 1985), any conic: p [m], f, g, h, k [-], true longitude L [rad].
    """
    def __init__(self, semi_latus_rectum: typing.SupportsFloat | typing.SupportsIndex, f: typing.SupportsFloat | typing.SupportsIndex, g: typing.SupportsFloat | typing.SupportsIndex, h: typing.SupportsFloat | typing.SupportsIndex, k: typing.SupportsFloat | typing.SupportsIndex, true_longitude: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def f(self) -> float:
        """
        e cos(omega + Omega)
        """
    @f.setter
    def f(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def g(self) -> float:
        """
        e sin(omega + Omega)
        """
    @g.setter
    def g(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def h(self) -> float:
        """
        tan(i/2) cos Omega
        """
    @h.setter
    def h(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k(self) -> float:
        """
        tan(i/2) sin Omega
        """
    @k.setter
    def k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def semi_latus_rectum(self) -> float:
        """
        p [m]
        """
    @semi_latus_rectum.setter
    def semi_latus_rectum(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def true_longitude(self) -> float:
        """
        L = Omega + omega + nu [rad]
        """
    @true_longitude.setter
    def true_longitude(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class KeplerPropagator:
    """
    A two-body orbit from a reference state [m, m/s] at a reference time t0 [s] (plain seconds on the caller's time scale).
    """
    def __init__(self, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], reference_time: typing.SupportsFloat | typing.SupportsIndex = 0.0, gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> None:
        """
        state: (6,) array [m, m/s]; reference_time: t0 [s]; gm [m^3/s^2] (default EGM96 Earth).
        """
    def state_at(self, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
        """
        State(s) at time(s) t [s]: scalar -> (6,), shape (N,) -> (N, 6) [m, m/s].
        """
    @property
    def gm(self) -> float:
        """
        gm [m^3/s^2]
        """
    @property
    def reference_state(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The reference state [x, y, z, vx, vy, vz] (m, m/s).
        """
    @property
    def reference_time(self) -> float:
        """
        t0 [s]
        """
class JplEphemeris:
    """
    A JPL ephemeris read from an SPK file (type 2 Chebyshev
    segments, e.g. DE421). Positions [m] and velocities [m/s] on ICRF axes (GCRF for geocentric
    vectors), at epochs converted to TDB. Bodies are NAIF ids: JplEphemeris.SUN (10), MOON (301),
    EARTH (399), EARTH_MOON_BARYCENTER (3), SOLAR_SYSTEM_BARYCENTER (0). The shipped file is DE421
    trimmed to 1999-12-28 .. 2051-01-01 TDB (JplEphemeris.load_default()). Epochs outside the
    coverage raise ValueError naming the file and the epoch.
    """
    EARTH: typing.ClassVar[int] = 399
    EARTH_MOON_BARYCENTER: typing.ClassVar[int] = 3
    MOON: typing.ClassVar[int] = 301
    SOLAR_SYSTEM_BARYCENTER: typing.ClassVar[int] = 0
    SUN: typing.ClassVar[int] = 10
    @staticmethod
    def default_path() -> str:
        """
        data directory + '/ephemeris/de421_2000_2050.bsp'.
        """
    @staticmethod
    def load(path: str) -> JplEphemeris:
        """
        Reads an SPK file (ValueError if unreadable or invalid).
        """
    @staticmethod
    def load_default() -> JplEphemeris:
        """
        Reads the shipped DE421 extract (default_path()).
        """
    def covers(self, epoch: Epoch) -> bool:
        """
        True when the geocentric Sun and Moon can be evaluated at the epoch.
        """
    def moon_position(self, epoch: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Geocentric Moon position [m], GCRF: (3,) or (N, 3).
        """
    def moon_state(self, epoch: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Geocentric Moon state [m, m/s], GCRF: (6,) or (N, 6).
        """
    def position(self, target: typing.SupportsInt | typing.SupportsIndex, center: typing.SupportsInt | typing.SupportsIndex, epoch: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Position [m] of `target` relative to `center` at an Epoch (3,) or a sequence of epochs (N, 3).
        """
    def segments(self) -> list:
        """
        The file's segments as dicts (target, center, frame, type, begin_tdb, end_tdb [TDB s past J2000]).
        """
    def state(self, target: typing.SupportsInt | typing.SupportsIndex, center: typing.SupportsInt | typing.SupportsIndex, epoch: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        State [m, m/s] of `target` relative to `center`: (6,) or (N, 6).
        """
    def sun_position(self, epoch: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Geocentric Sun position [m], GCRF: (3,) or (N, 3).
        """
    def sun_state(self, epoch: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Geocentric Sun state [m, m/s], GCRF: (6,) or (N, 6).
        """
    @property
    def path(self) -> str:
        """
        The file this ephemeris was read from.
        """
class Jb2008Indices:
    """
    The JB2008 solar and geomagnetic inputs at an instant:
    F10, S10 (of the UTC day before) and M10 (2 days before), Y10 (5 days before) [sfu], each with its
    81-day centred mean with the same lag (f10b, s10b, m10b, y10b), and dstdtc, the Dst-derived
    exospheric temperature change [K] of the UTC hour (Bowman et al. 2008, AIAA 2008-6438).
    """
    def __init__(self, f10: typing.SupportsFloat | typing.SupportsIndex, f10b: typing.SupportsFloat | typing.SupportsIndex, s10: typing.SupportsFloat | typing.SupportsIndex, s10b: typing.SupportsFloat | typing.SupportsIndex, m10: typing.SupportsFloat | typing.SupportsIndex, m10b: typing.SupportsFloat | typing.SupportsIndex, y10: typing.SupportsFloat | typing.SupportsIndex, y10b: typing.SupportsFloat | typing.SupportsIndex, dstdtc: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def dstdtc(self) -> float:
        ...
    @dstdtc.setter
    def dstdtc(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def f10(self) -> float:
        ...
    @f10.setter
    def f10(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def f10b(self) -> float:
        ...
    @f10b.setter
    def f10b(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def m10(self) -> float:
        ...
    @m10.setter
    def m10(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def m10b(self) -> float:
        ...
    @m10b.setter
    def m10b(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def s10(self) -> float:
        ...
    @s10.setter
    def s10(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def s10b(self) -> float:
        ...
    @s10b.setter
    def s10b(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y10(self) -> float:
        ...
    @y10.setter
    def y10(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y10b(self) -> float:
        ...
    @y10b.setter
    def y10b(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Jb2008Atmosphere:
    """
    JB2008 at an epoch and an ITRF position [m]: geodetic
    (WGS-84) latitude, longitude and height of the position, the Sun's Earth-fixed direction from the
    low-precision series (Montenbruck & Gill), UTC MJD, and the indices from SOLFSMY.TXT / DTCFILE.TXT
    with the JB2008 lags (load_default(): the shipped files, 1997-01-06 to 2026-01-30 UTC; ValueError
    naming the instant, the missing day and the file outside them) or constant (Jb2008Atmosphere(indices)).
    """
    @staticmethod
    def default_dtc_path() -> str:
        ...
    @staticmethod
    def default_solar_path() -> str:
        ...
    @staticmethod
    def load(solfsmy_path: str, dtcfile_path: str, eop: EopTable = ...) -> Jb2008Atmosphere:
        """
        Other SOLFSMY.TXT and DTCFILE.TXT files (ValueError naming the file and line).
        """
    @staticmethod
    def load_default(eop: EopTable = ...) -> Jb2008Atmosphere:
        """
        The shipped data/space_weather/SOLFSMY.TXT and DTCFILE.TXT (loaded once and shared).
        """
    def __init__(self, indices: Jb2008Indices, eop: EopTable = ...) -> None:
        """
        Constant indices (ValueError if not finite or a solar index is not > 0).
        """
    def density(self, epoch: typing.Any, r_itrf: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        """
        Total density [kg/m^3] at an Epoch (or one per position) and ITRF positions [m], shape (3,) or (N, 3).
        """
    def indices_at(self, epoch: Epoch) -> Jb2008Indices:
        """
        The Jb2008Indices at an epoch.
        """
    def name(self) -> str:
        ...
class EventSettings:
    """
    One orbit event for propagate_numerical(events=[...]),
    as a case file's propagation.events gives it (cases/README.md): a crossing (node, apsis,
    umbra, penumbra), a geodetic height, an instant, or an impulsive manoeuvre. Every event may
    stop the propagation (stop=True); crossings and heights may take a direction ('increasing',
    'decreasing' or 'both'). Build one with the static constructors.
    """
    @staticmethod
    def altitude(altitude: typing.SupportsFloat | typing.SupportsIndex, direction: str | None = None, stop: bool = False) -> EventSettings:
        """
        A geodetic height (WGS-84) crossed [m]; direction 'decreasing' = descent through it.
        """
    @staticmethod
    def crossing(kind: str, direction: str | None = None, stop: bool = False) -> EventSettings:
        """
        A crossing: kind one of 'ascending_node', 'descending_node', 'node', 'periapsis', 'apoapsis', 'apsis', 'umbra', 'penumbra' (decreasing = entry into the shadow).
        """
    @staticmethod
    def date(at: Epoch | typing.SupportsFloat | typing.SupportsIndex, stop: bool = False) -> EventSettings:
        """
        An instant: an Epoch, or seconds after the start.
        """
    @staticmethod
    def manoeuvre(at: Epoch | typing.SupportsFloat | typing.SupportsIndex, delta_v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], frame: str = 'rsw', isp: typing.SupportsFloat | typing.SupportsIndex = 0.0, stop: bool = False) -> EventSettings:
        """
        An impulsive manoeuvre at `at` (an Epoch, or seconds after the start): delta_v (3,) [m/s] in frame 'rsw' (radial, along-track, cross-track), 'vnc', 'lvlh', 'lvlh_ccsds' or 'gcrf'; the mass reduced by the rocket equation with isp [s] (0: no mass change). With stop=True the propagation ends just after the burn.
        """
    def __repr__(self) -> str:
        ...
    @property
    def direction(self) -> str | None:
        """
        The crossing direction, or None (both).
        """
    @property
    def kind(self) -> str:
        """
        The event's kind ('ascending_node', ..., 'altitude', 'date', 'manoeuvre').
        """
    @property
    def name(self) -> str:
        """
        The name in results ('' for the default name).
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def stop(self) -> bool:
        """
        Whether the propagation ends at the event.
        """
    @stop.setter
    def stop(self, arg0: bool) -> None:
        ...
class SpacecraftSettings:
    """
    The spacecraft as the orbit's force model sees it
    (cannonball), as a case file's spacecraft: mass [kg], drag_area [m^2], drag_coefficient Cd,
    srp_area [m^2], reflectivity_coefficient Cr (1 absorbing .. 2 mirror).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Every attribute may be given by keyword: mass, drag_area, drag_coefficient, srp_area, reflectivity_coefficient.
        """
    def __repr__(self) -> str:
        ...
    @property
    def drag_area(self) -> float:
        """
        [m^2]
        """
    @drag_area.setter
    def drag_area(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drag_coefficient(self) -> float:
        """
        Cd [-]
        """
    @drag_coefficient.setter
    def drag_coefficient(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        [kg]
        """
    @mass.setter
    def mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reflectivity_coefficient(self) -> float:
        """
        Cr [-]
        """
    @reflectivity_coefficient.setter
    def reflectivity_coefficient(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def srp_area(self) -> float:
        """
        [m^2]
        """
    @srp_area.setter
    def srp_area(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GravitySettings:
    """
    Earth gravity, as a case file's forces.gravity:
    model 'point_mass' | 'zonal' (closed-form J2..J6, degree 2..6) | 'egm96' | 'jgm3' | 'file' (the
    ICGEM .gfc file `file`), to degree and order (order 0: zonal terms only).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Every attribute may be given by keyword: model, degree, order, file.
        """
    def __repr__(self) -> str:
        ...
    @property
    def degree(self) -> int:
        """
        Maximum degree.
        """
    @degree.setter
    def degree(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def file(self) -> str:
        """
        model 'file': the path of the ICGEM .gfc file.
        """
    @file.setter
    def file(self, arg0: str) -> None:
        ...
    @property
    def model(self) -> str:
        """
        The model's name.
        """
    @model.setter
    def model(self, arg1: str) -> None:
        ...
    @property
    def order(self) -> int:
        """
        Maximum order (<= degree).
        """
    @order.setter
    def order(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class SrpSettings:
    """
    Solar radiation pressure (cannonball), as a case file's
    forces.srp: enabled, the Earth's shadow 'none' | 'cylindrical' | 'conical', the Moon's shadow,
    the pressure at 1 au [N/m^2] (default 1361 W/m^2 / c) and the radius of the Earth sphere of the
    shadow [m] (default 6378136.3, also that of the umbra/penumbra events).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Every attribute may be given by keyword: enabled, shadow, moon_shadow, solar_pressure, earth_radius.
        """
    def __repr__(self) -> str:
        ...
    @property
    def earth_radius(self) -> float:
        """
        Radius of the Earth sphere of the shadow [m].
        """
    @earth_radius.setter
    def earth_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def enabled(self) -> bool:
        """
        Whether the force model has the SRP term.
        """
    @enabled.setter
    def enabled(self, arg0: bool) -> None:
        ...
    @property
    def moon_shadow(self) -> bool:
        """
        Also the Moon's conical shadow.
        """
    @moon_shadow.setter
    def moon_shadow(self, arg0: bool) -> None:
        ...
    @property
    def shadow(self) -> str:
        """
        The shadow model's name.
        """
    @shadow.setter
    def shadow(self, arg1: str) -> None:
        ...
    @property
    def solar_pressure(self) -> float:
        """
        Radiation pressure at 1 au [N/m^2].
        """
    @solar_pressure.setter
    def solar_pressure(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ForceSettings:
    """
    The force model of a numerical propagation, as a case
    file's forces: section: gravity (a GravitySettings), drag (bool; the atmosphere is the
    environment's), srp (an SrpSettings), third_bodies (['sun', 'moon']), relativity (bool) and the
    ephemeris of the Sun and Moon: 'de421' (the shipped extract), 'analytic' or the path of a JPL SPK
    file. describe() gives the force model's description, one line per term.
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Every attribute may be given by keyword: gravity, drag, srp, third_bodies, relativity, ephemeris.
        """
    def __repr__(self) -> str:
        ...
    def describe(self, spacecraft: SpacecraftSettings = ..., environment: EnvironmentSettings = ...) -> list[str]:
        """
        The force model these settings build (with the spacecraft's properties and the environment's
        atmosphere and space weather), one line per term: the lines a case report prints as
        'Force model: ...' and propagate_numerical returns as 'force_model'. Builds the model (reads
        the gravity field, the space-weather file): InvalidInputError for settings it cannot build.
        """
    @property
    def drag(self) -> bool:
        """
        Atmospheric drag in the environment's atmosphere.
        """
    @drag.setter
    def drag(self, arg1: bool) -> None:
        ...
    @property
    def ephemeris(self) -> str:
        """
        'de421', 'analytic' or the path of a JPL SPK file.
        """
    @ephemeris.setter
    def ephemeris(self, arg1: str) -> None:
        ...
    @property
    def gravity(self) -> GravitySettings:
        """
        Earth gravity (a GravitySettings; assign a new one to change it).
        """
    @gravity.setter
    def gravity(self, arg0: GravitySettings) -> None:
        ...
    @property
    def relativity(self) -> bool:
        """
        The Schwarzschild term.
        """
    @relativity.setter
    def relativity(self, arg0: bool) -> None:
        ...
    @property
    def srp(self) -> SrpSettings:
        """
        Solar radiation pressure (an SrpSettings).
        """
    @srp.setter
    def srp(self, arg0: SrpSettings) -> None:
        ...
    @property
    def third_bodies(self) -> list[str]:
        """
        Third bodies by name ('sun', 'moon').
        """
    @third_bodies.setter
    def third_bodies(self, arg1: collections.abc.Sequence[str]) -> None:
        ...
class EnvironmentSettings:
    """
    A case file's environment: the atmosphere (a
    satforge.atmosphere.AtmosphereSettings) and its space-weather source (a
    satforge.atmosphere.SpaceWeather; None: the shipped file), used by drag.
    """
    def __init__(self, **kwargs) -> None:
        """
        Every attribute may be given by keyword: atmosphere, space_weather.
        """
    def __repr__(self) -> str:
        ...
    @property
    def atmosphere(self) -> _atmosphere.AtmosphereSettings:
        """
        The atmosphere model (an AtmosphereSettings).
        """
    @atmosphere.setter
    def atmosphere(self, arg0: _atmosphere.AtmosphereSettings) -> None:
        ...
    @property
    def space_weather(self) -> _atmosphere.SpaceWeather:
        """
        The space-weather source (a SpaceWeather, read when first used); None sets the default.
        """
    @space_weather.setter
    def space_weather(self, arg1: _atmosphere.SpaceWeather) -> None:
        ...
class PropagationSettings:
    """
    A case file's propagation: the propagator
    ('kepler' | 'numerical' | 'j2_secular' | 'sgp4'), duration and output step [s], the equations
    ('equinoctial' | 'cowell' | 'encke') and position tolerance [m] of the numerical propagator, the
    Earth orientation ('default', 'none' or a file's path), the SGP4 constants and operation mode, and
    the events (a list of EventSettings; assign a new list to change them).
    """
    def __init__(self, **kwargs) -> None:
        """
        Every attribute may be given by keyword: propagator, duration, step, equations, position_tolerance, eop, sgp4_constants, sgp4_opsmode, events.
        """
    def __repr__(self) -> str:
        ...
    @property
    def duration(self) -> float:
        """
        [s]
        """
    @duration.setter
    def duration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def eop(self) -> str:
        """
        'default' (the shipped EOP file), 'none' (zero EOP) or a file's path.
        """
    @eop.setter
    def eop(self, arg1: str) -> None:
        ...
    @property
    def equations(self) -> str:
        """
        numerical: the equations' form.
        """
    @equations.setter
    def equations(self, arg1: str) -> None:
        ...
    @property
    def events(self) -> list[EventSettings]:
        """
        numerical: the events detected (EventSettings).
        """
    @events.setter
    def events(self, arg0: collections.abc.Sequence[EventSettings]) -> None:
        ...
    @property
    def position_tolerance(self) -> float:
        """
        numerical: [m]
        """
    @position_tolerance.setter
    def position_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def propagator(self) -> str:
        """
        The propagator's name.
        """
    @propagator.setter
    def propagator(self, arg1: str) -> None:
        ...
    @property
    def sgp4_constants(self) -> str:
        """
        sgp4: the constant set.
        """
    @sgp4_constants.setter
    def sgp4_constants(self, arg1: str) -> None:
        ...
    @property
    def sgp4_opsmode(self) -> str:
        """
        sgp4: the operation mode.
        """
    @sgp4_opsmode.setter
    def sgp4_opsmode(self, arg1: str) -> None:
        ...
    @property
    def step(self) -> float:
        """
        Output step [s].
        """
    @step.setter
    def step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CaseSettings:
    """
    What a case file says (satforge.load_case): its name, epoch,
    and the settings of its numerical propagation, as the Python classes propagate_numerical takes
    (forces, spacecraft, environment, propagation; attributes of the loaded case, changed in place).
    """
    environment: EnvironmentSettings
    forces: ForceSettings
    propagation: PropagationSettings
    spacecraft: SpacecraftSettings
    def __repr__(self) -> str:
        ...
    def initial_state(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The orbit's GCRF state at the case epoch (6,) [m, m/s], as the case's propagators start from it.
        """
    @property
    def analyses(self) -> list[str]:
        """
        The analyses' names, in order.
        """
    @property
    def description(self) -> str:
        ...
    @property
    def file(self) -> str:
        """
        The case file's path ('' for text).
        """
    @property
    def name(self) -> str:
        ...
    @property
    def start(self) -> Epoch:
        """
        The case epoch.
        """
    @start.setter
    def start(self, arg0: Epoch) -> None:
        ...
class MeteoroidEnvironment:
    """
    Meteoroid focusing G, Earth shielding sf and spacecraft-motion factor K at an altitude (environment/meteoroids.hpp).
    """
    def flux(self, mass: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        """
        Cumulative flux [m^-2 s^-1] of mass >= `mass` [kg]: Grün x G sf K (ECSS eq. C-15).
        """
    @property
    def altitude(self) -> float:
        """
        [m]
        """
    @property
    def focusing_factor(self) -> float:
        """
        G [-]
        """
    @property
    def mean_impact_speed(self) -> float:
        """
        [m/s]
        """
    @property
    def motion_factor(self) -> float:
        """
        K [-]
        """
    @property
    def shielding_factor(self) -> float:
        """
        sf [-]
        """
    @property
    def spacecraft_speed(self) -> float:
        """
        [m/s]
        """
    @property
    def total_factor(self) -> float:
        """
        G sf K
        """
class BrouwerLyddaneModel:
    """
    The zonal field of Brouwer-Lyddane mean elements: gm [m^3/s^2], radius [m], j2 [-] about the inertial z axis (defaults EGM96).
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, gm: typing.SupportsFloat | typing.SupportsIndex, radius: typing.SupportsFloat | typing.SupportsIndex, j2: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gm(self) -> float:
        """
        GM [m^3/s^2]
        """
    @gm.setter
    def gm(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def j2(self) -> float:
        """
        unnormalised J2 [-]
        """
    @j2.setter
    def j2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        reference radius [m]
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class BrouwerMeanElements:
    """
    Brouwer-Lyddane MEAN elements (first order in J2): a [m], e, i, raan,
    argument_of_periapsis, mean_anomaly [rad]. Not osculating: convert with brouwer_mean_to_osculating
    or brouwer_mean_to_state before using them as a state.
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, semi_major_axis: typing.SupportsFloat | typing.SupportsIndex, eccentricity: typing.SupportsFloat | typing.SupportsIndex, inclination: typing.SupportsFloat | typing.SupportsIndex, raan: typing.SupportsFloat | typing.SupportsIndex = 0.0, argument_of_periapsis: typing.SupportsFloat | typing.SupportsIndex = 0.0, mean_anomaly: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def argument_of_periapsis(self) -> float:
        """
        mean omega [rad]
        """
    @argument_of_periapsis.setter
    def argument_of_periapsis(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def eccentricity(self) -> float:
        """
        mean e [-]
        """
    @eccentricity.setter
    def eccentricity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inclination(self) -> float:
        """
        mean i [rad]
        """
    @inclination.setter
    def inclination(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_anomaly(self) -> float:
        """
        mean M [rad]
        """
    @mean_anomaly.setter
    def mean_anomaly(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def raan(self) -> float:
        """
        mean RAAN [rad]
        """
    @raan.setter
    def raan(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def semi_major_axis(self) -> float:
        """
        mean a [m]
        """
    @semi_major_axis.setter
    def semi_major_axis(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class BrouwerMeanIterationSettings:
    """
    Osculating -> mean iteration: tolerance (on |da|/a and the other non-singular components) and max_iterations.
    """
    def __init__(self) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        ...
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tolerance(self) -> float:
        ...
    @tolerance.setter
    def tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RepeatGroundTrack:
    """
    A repeat ground-track solution (SI: m, s, rad).
    """
    def __repr__(self) -> str:
        ...
    @property
    def altitude(self) -> float:
        """
        a - R [m]
        """
    @property
    def days(self) -> int:
        ...
    @property
    def eccentricity(self) -> float:
        ...
    @property
    def equator_spacing(self) -> float:
        """
        [m]
        """
    @property
    def inclination(self) -> float:
        """
        mean i [rad]
        """
    @property
    def nodal_day(self) -> float:
        """
        [s]
        """
    @property
    def nodal_period(self) -> float:
        """
        [s]
        """
    @property
    def repeat_period(self) -> float:
        """
        [s]
        """
    @property
    def revolutions(self) -> int:
        ...
    @property
    def semi_major_axis(self) -> float:
        """
        mean a [m]
        """
    @property
    def shift_per_revolution(self) -> float:
        """
        [m]
        """
class FrozenOrbit:
    """
    J2/J3 frozen mean eccentricity and argument of perigee [rad].
    """
    @property
    def argument_of_periapsis(self) -> float:
        ...
    @property
    def eccentricity(self) -> float:
        ...
    @property
    def first_order_eccentricity(self) -> float:
        ...
    @property
    def iterations(self) -> int:
        ...
class WalkerSatellite:
    """
    One satellite of a Walker pattern: plane, slot, mean elements.
    """
    @property
    def elements(self) -> BrouwerMeanElements:
        ...
    @property
    def plane(self) -> int:
        ...
    @property
    def slot(self) -> int:
        ...
class Panel:
    """
    A flat one-sided panel in body axes (spacecraft/panel.hpp).
    """
    @property
    def absorptivity(self) -> float:
        ...
    @property
    def area(self) -> float:
        """
        [m^2]
        """
    @property
    def centre(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        centroid, body axes [m]
        """
    @property
    def diffuse_reflectivity(self) -> float:
        ...
    @property
    def drag_coefficient(self) -> float:
        ...
    @property
    def normal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        outward unit normal, body axes
        """
    @property
    def specular_reflectivity(self) -> float:
        ...
class MassProperties:
    """
    Mass, centre of mass and inertia about it (body axes).
    """
    @property
    def centre_of_mass(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def inertia_about_com(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [kg m^2]
        """
    @property
    def mass(self) -> float:
        """
        [kg]
        """
    @property
    def principal_axes(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        columns: principal axes
        """
    @property
    def principal_moments(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        ascending [kg m^2]
        """
class PanelLoad:
    """
    Force and torque on a panel set (attitude/panel_torques.hpp).
    """
    @property
    def centre_of_pressure(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N], body axes
        """
    @property
    def projected_area(self) -> float:
        """
        [m^2]
        """
    @property
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m] about the reference point
        """
class WorstCaseTorque:
    """
    One line of the worst-case budget.
    """
    @property
    def area(self) -> float:
        """
        [m^2]
        """
    @property
    def arm(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        CP - CM [m]
        """
    @property
    def assumptions(self) -> list[str]:
        ...
    @property
    def centre_of_pressure(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def direction(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def force(self) -> float:
        """
        [N]
        """
    @property
    def name(self) -> str:
        ...
    @property
    def panel_area(self) -> float:
        """
        [m^2]
        """
    @property
    def torque(self) -> float:
        """
        [N m]
        """
    @property
    def torque_vector(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m]
        """
class WorstCaseBudget:
    """
    The four worst-case torques and their sum.
    """
    @property
    def aerodynamic(self) -> WorstCaseTorque:
        ...
    @property
    def gravity_gradient(self) -> WorstCaseTorque:
        ...
    @property
    def magnetic(self) -> WorstCaseTorque:
        ...
    @property
    def solar_radiation(self) -> WorstCaseTorque:
        ...
    @property
    def total(self) -> float:
        """
        [N m]
        """
class TorqueStatistics:
    """
    Per-axis statistics over whole orbits.
    """
    @property
    def cyclic_momentum(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        half peak-to-peak [N m s]
        """
    @property
    def max_abs(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m]
        """
    @property
    def max_magnitude(self) -> float:
        """
        [N m]
        """
    @property
    def orbits(self) -> int:
        ...
    @property
    def period(self) -> float:
        """
        [s]
        """
    @property
    def rms(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m]
        """
    @property
    def secular_momentum_per_orbit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m s]
        """
    @property
    def secular_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m]
        """
class WheelSizing:
    """
    Reaction-wheel sizing (actuators/reaction_wheel_sizing.hpp).
    """
    @property
    def orbits_to_saturation(self) -> float:
        ...
    @property
    def required_momentum_per_orbit(self) -> float:
        """
        [N m s]
        """
    @property
    def required_torque(self) -> float:
        """
        [N m]
        """
    @property
    def secular_momentum_per_orbit(self) -> float:
        """
        [N m s]
        """
    @property
    def time_to_saturation(self) -> float:
        """
        [s]
        """
class UnloadingSizing:
    """
    Momentum unloading by magnetorquers.
    """
    @property
    def dipole(self) -> float:
        """
        [A m^2]
        """
    @property
    def total_torque(self) -> float:
        """
        [N m]
        """
    @property
    def unloading_torque(self) -> float:
        """
        [N m]
        """
class Sgp4Gravity:
    """
    SGP4 constant sets (AIAA 2006-6753 table 1).
    
    Members:
    
      WGS72_OLD
    
      WGS72 : the set element sets are fitted with (default)
    
      WGS84
    """
    WGS72: typing.ClassVar[Sgp4Gravity]
    WGS72_OLD: typing.ClassVar[Sgp4Gravity]
    WGS84: typing.ClassVar[Sgp4Gravity]
    __members__: typing.ClassVar[dict[str, Sgp4Gravity]]
    @typing.overload
    def __eq__(self, other: Sgp4Gravity) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Sgp4Gravity) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Sgp4Status:
    """
    Outcome of an SGP4 evaluation (the published error codes).
    
    Members:
    
      OK
    
      MEAN_ECCENTRICITY
    
      MEAN_MOTION
    
      PERTURBED_ECCENTRICITY
    
      SEMI_LATUS_RECTUM
    
      DECAYED
    """
    DECAYED: typing.ClassVar[Sgp4Status]
    MEAN_ECCENTRICITY: typing.ClassVar[Sgp4Status]
    MEAN_MOTION: typing.ClassVar[Sgp4Status]
    OK: typing.ClassVar[Sgp4Status]
    PERTURBED_ECCENTRICITY: typing.ClassVar[Sgp4Status]
    SEMI_LATUS_RECTUM: typing.ClassVar[Sgp4Status]
    __members__: typing.ClassVar[dict[str, Sgp4Status]]
    @typing.overload
    def __eq__(self, other: Sgp4Status) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Sgp4Status) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Tle:
    """
    A two-line element set, fields in the format's own units (degrees, rev/day); see satforge/meanelements/tle.hpp.
    """
    classification: str
    international_designator: str
    name: str
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def lines(self) -> tuple[str, str]:
        """
        The two lines (with checksums).
        """
    @property
    def arg_perigee_deg(self) -> float:
        ...
    @arg_perigee_deg.setter
    def arg_perigee_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def bstar(self) -> float:
        """
        B* [1/Earth radii]
        """
    @bstar.setter
    def bstar(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def catalog_number(self) -> int:
        ...
    @catalog_number.setter
    def catalog_number(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def eccentricity(self) -> float:
        ...
    @eccentricity.setter
    def eccentricity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def element_set_number(self) -> int:
        ...
    @element_set_number.setter
    def element_set_number(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def ephemeris_type(self) -> int:
        ...
    @ephemeris_type.setter
    def ephemeris_type(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def epoch(self) -> Epoch:
        """
        The element epoch (Epoch, UTC).
        """
    @property
    def epoch_day(self) -> float:
        ...
    @epoch_day.setter
    def epoch_day(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def epoch_year(self) -> int:
        ...
    @epoch_year.setter
    def epoch_year(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inclination_deg(self) -> float:
        ...
    @inclination_deg.setter
    def inclination_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_anomaly_deg(self) -> float:
        ...
    @mean_anomaly_deg.setter
    def mean_anomaly_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_motion_ddot(self) -> float:
        """
        second derivative / 6 [rev/day^3]
        """
    @mean_motion_ddot.setter
    def mean_motion_ddot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_motion_dot(self) -> float:
        """
        first derivative of mean motion / 2 [rev/day^2]
        """
    @mean_motion_dot.setter
    def mean_motion_dot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_motion_rev_day(self) -> float:
        """
        Kozai mean motion [rev/day]
        """
    @mean_motion_rev_day.setter
    def mean_motion_rev_day(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def raan_deg(self) -> float:
        ...
    @raan_deg.setter
    def raan_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def revolution_number(self) -> int:
        ...
    @revolution_number.setter
    def revolution_number(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class Omm:
    """
    A CCSDS OMM with SGP4 mean elements (CCSDS 502.0-B-3 section 4); the elements as a Tle.
    """
    creation_date: str
    elements: Tle
    object_id: str
    originator: str
    version: str
    def __init__(self, tle: Tle, originator: str = 'satforge', creation_date: str = '') -> None:
        """
        The OMM of a TLE (OBJECT_ID from the international designator).
        """
    def to_kvn(self) -> str:
        """
        The message in KVN.
        """
    @property
    def comments(self) -> list[str]:
        ...
    @comments.setter
    def comments(self, arg0: collections.abc.Sequence[str]) -> None:
        ...
class Sgp4:
    """
    SGP4/SDP4 for one element set (AIAA 2006-6753): TEME states with status codes.
    """
    @typing.overload
    def __init__(self, tle: Tle, gravity: str | Sgp4Gravity = 'wgs72', opsmode: str = 'i') -> None:
        """
        From a Tle; gravity 'wgs72' (default), 'wgs84' or 'wgs72old'; opsmode 'i' (improved, default) or 'a'.
        """
    @typing.overload
    def __init__(self, line1: str, line2: str, gravity: str | Sgp4Gravity = 'wgs72', opsmode: str = 'i') -> None:
        ...
    def propagate_minutes(self, tsince: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> tuple:
        """
        Evaluates at tsince minutes after the epoch (scalar or 1-D array): (status, r [km], v [km/s]) in TEME; status 0 = ok, else the AIAA 2006-6753 error code with NaN state. Arrays use the batch kernel.
        """
    def state_after(self, seconds: typing.SupportsFloat | typing.SupportsIndex) -> tuple[Sgp4Status, numpy.typing.NDArray[numpy.float64]]:
        """
        (status, state (6,) [m, m/s] TEME) `seconds` after the epoch (scalar model).
        """
    def state_at(self, epoch: Epoch, frame: str | Frame = 'teme', eop: EopValues = ...) -> tuple[Sgp4Status, numpy.typing.NDArray[numpy.float64]]:
        """
        (status, state (6,) [m, m/s]) at an Epoch in a frame (teme, gcrf, eme2000, itrf; through the frames layer with `eop`).
        """
    @property
    def catalog_number(self) -> int:
        ...
    @property
    def deep_space(self) -> bool:
        """
        True when the period is >= 225 min (SDP4 terms).
        """
    @property
    def epoch(self) -> Epoch:
        """
        Element epoch (UTC).
        """
class Sgp4Batch:
    """
    SGP4/SDP4 for many element sets: a structure-of-arrays vector kernel (near-Earth) and the scalar model (deep space), on threads, the GIL released.
    """
    def __init__(self, tles: collections.abc.Sequence[Tle], gravity: str | Sgp4Gravity = 'wgs72', opsmode: str = 'i') -> None:
        """
        From a list of Tle.
        """
    def __len__(self) -> int:
        ...
    def propagate_jd(self, jd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], fr: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], threads: typing.SupportsInt | typing.SupportsIndex = 0) -> tuple:
        """
        Every satellite at the UTC Julian dates jd + fr (as python-sgp4's SatrecArray.sgp4): (status, r, v) as propagate_minutes.
        """
    def propagate_minutes(self, tsince: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], threads: typing.SupportsInt | typing.SupportsIndex = 0) -> tuple:
        """
        Every satellite at every tsince [min] after its own epoch: (status (n_sat, n_t) uint8, r (n_sat, n_t, 3) km, v (n_sat, n_t, 3) km/s), TEME. threads 0 = all cores.
        """
    @property
    def near_earth_count(self) -> int:
        ...
def aerodynamic_load(panels: collections.abc.Sequence[Panel], reference: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], velocity_body: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], density: typing.SupportsFloat | typing.SupportsIndex) -> PanelLoad:
    """
    Free-molecular drag on flat panels: F_i = -1/2 rho v^2 C_D,i A_i (n.v^) v^ (Wertz 1978 sec. 17.2); velocity relative to the atmosphere [m/s], density [kg/m^3].
    """
def apoapsis_radius(elements: KeplerianElements) -> float:
    """
    Apoapsis radius p / (1 - e) [m] of an ellipse (ValueError for e >= 1).
    """
def atomic_oxygen_exposure(state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], state_epoch: Epoch, start: Epoch, duration: typing.SupportsFloat | typing.SupportsIndex, step: typing.SupportsFloat | typing.SupportsIndex = 60.0, space_weather: dict = {}, surface: str = 'ram', normal: typing.Any = None, thermal: bool = False) -> dict:
    """
    Atomic-oxygen fluence [atoms/m^2] along the two-body orbit of `state` (GCRF [m, m/s] at state_epoch) from `start` over `duration` [s] every `step` [s], NRLMSISE-00 O density with `space_weather` ({'f107', 'f107a', 'ap'} constant, {'monthly_f107': {year: [12]}, 'ap'} or {'file': path or 'default'}); surface 'ram' or a local frame name ('rsw', ...) with `normal`. Returns fluence, duration, samples and per-year and per-day dicts.
    """
def atomic_oxygen_flux(n_o: typing.SupportsFloat | typing.SupportsIndex, v_rel: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], normal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], temperature: typing.SupportsFloat | typing.SupportsIndex = 1000.0, thermal: bool = False) -> float:
    """
    Atomic-oxygen flux [m^-2 s^-1] on a surface (outward normal) moving at v_rel [m/s] relative to the atmosphere, O density n_o [m^-3]; thermal=True adds the Maxwellian thermal speed at temperature [K].
    """
def bdot_detumbling_time(inertia: typing.SupportsFloat | typing.SupportsIndex, initial_rate: typing.SupportsFloat | typing.SupportsIndex, final_rate: typing.SupportsFloat | typing.SupportsIndex, dipole: typing.SupportsFloat | typing.SupportsIndex, field: typing.SupportsFloat | typing.SupportsIndex, efficiency: typing.SupportsFloat | typing.SupportsIndex = 0.6366197723675814) -> float:
    """
    Saturated B-dot estimate t = J (w0 - wf) / (eta m B) [s] (actuators/detumbling.hpp).
    """
def beta_angle(sun: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], raan: typing.SupportsFloat | typing.SupportsIndex, inclination: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Beta angle [rad] of the plane (raan, i) [rad].
    """
def beta_angle_history(mean: BrouwerMeanElements, start: Epoch, duration: typing.SupportsFloat | typing.SupportsIndex, step: typing.SupportsFloat | typing.SupportsIndex, model: BrouwerLyddaneModel = ...) -> dict:
    """
    Beta angle and eclipse per revolution over duration [s] every step [s]: dict of arrays t [s], beta [rad], raan [rad], eclipse_fraction, eclipse_duration [s].
    """
def box_panels(length_x: typing.SupportsFloat | typing.SupportsIndex, width_y: typing.SupportsFloat | typing.SupportsIndex, height_z: typing.SupportsFloat | typing.SupportsIndex, corner: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., drag_coefficient: typing.SupportsFloat | typing.SupportsIndex = 2.0, absorptivity: typing.SupportsFloat | typing.SupportsIndex = 1.0, specular_reflectivity: typing.SupportsFloat | typing.SupportsIndex = 0.0, diffuse_reflectivity: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> list[Panel]:
    """
    The six outward faces (+x, -x, +y, -y, +z, -z) of a box with its minimum corner at `corner` [m].
    """
def brouwer_from_kozai_mean_motion(n_kozai: typing.SupportsFloat | typing.SupportsIndex, eccentricity: typing.SupportsFloat | typing.SupportsIndex, inclination: typing.SupportsFloat | typing.SupportsIndex, gravity: str | Sgp4Gravity = 'wgs72') -> float:
    """
    Brouwer mean motion [rad/s] from a TLE's Kozai mean motion [rad/s] (Spacetrack Report #3 sec. 6).
    """
def brouwer_mean_to_osculating(mean: BrouwerMeanElements, model: BrouwerLyddaneModel = ...) -> KeplerianElements:
    """
    Osculating KeplerianElements of Brouwer-Lyddane mean elements (closed form, first order in J2, Lyddane's non-singular form; Schaub & Junkins 2009 App. F). DomainError near the critical inclination.
    """
def brouwer_mean_to_state(mean: BrouwerMeanElements, model: BrouwerLyddaneModel = ...) -> list:
    """
    Osculating Cartesian state [x, y, z, vx, vy, vz] (m, m/s) of mean elements (inertial frame, J2 about z).
    """
def brouwer_secular_advance(mean: BrouwerMeanElements, dt: typing.SupportsFloat | typing.SupportsIndex, model: BrouwerLyddaneModel = ...) -> BrouwerMeanElements:
    """
    Mean elements dt [s] later under the secular J2 rates (first order; the node rate with Brouwer's J2^2 term).
    """
def cartesian_to_equinoctial(states: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0, retrograde_factor: typing.SupportsInt | typing.SupportsIndex = 1) -> numpy.typing.NDArray[numpy.float64]:
    """
    Equinoctial elements [a (m), h, k, p, q, mean longitude (rad)] of states (6,) or (N, 6) [m, m/s] (ellipses; retrograde_factor +1 or -1). gm: gravitational parameter [m^3/s^2] (default: EGM96 Earth, 3.986004415e14).
    """
def cartesian_to_keplerian(states: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> numpy.typing.NDArray[numpy.float64]:
    """
    Classical elements [p (m), e, i, raan, argp, nu (rad)] of states [x, y, z, vx, vy, vz] (m, m/s), shape (6,) or (N, 6). Every conic. Circular orbits (e < CIRCULAR_ECCENTRICITY_THRESHOLD): argp = 0, nu = argument of latitude; equatorial (sin i < EQUATORIAL_INCLINATION_THRESHOLD): raan = 0, argp = longitude of periapsis; both: nu = true longitude (Vallado 4th ed., Algorithm 9). gm: gravitational parameter [m^3/s^2] (default: EGM96 Earth, 3.986004415e14).
    """
def cartesian_to_modified_equinoctial(states: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> numpy.typing.NDArray[numpy.float64]:
    """
    Modified equinoctial elements [p (m), f, g, h, k, L (rad)] of states (6,) or (N, 6) [m, m/s] (any conic; singular at i = pi). gm: gravitational parameter [m^3/s^2] (default: EGM96 Earth, 3.986004415e14).
    """
def conical_shadow(r_sat: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], r_sun: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], body_radius: typing.SupportsFloat | typing.SupportsIndex = 6378136.3, sun_radius: typing.SupportsFloat | typing.SupportsIndex = 695700000.0) -> typing.Any:
    """
    Fraction of the solar disc visible (0 umbra .. 1 sunlit), Montenbruck & Gill (2000) sec. 3.4.2, exact circle overlap. r_sat and r_sun [m] are relative to the occulting body's centre, shape (3,) or (N, 3) (one r_sun row serves all); body_radius defaults to the Earth's 6378136.3 m (use constants moon_radius and r - r_moon for the Moon).
    """
def cour_palais_critical_diameter(thickness: typing.SupportsFloat | typing.SupportsIndex, density: typing.SupportsFloat | typing.SupportsIndex, normal_speed: typing.SupportsFloat | typing.SupportsIndex, k: typing.SupportsFloat | typing.SupportsIndex = 1.8, wall_density: typing.SupportsFloat | typing.SupportsIndex = 2713.0, brinell_hardness: typing.SupportsFloat | typing.SupportsIndex = 95.0, sound_speed: typing.SupportsFloat | typing.SupportsIndex = 5100.0) -> float:
    """
    Ballistic-limit diameter [m] of a wall of `thickness` [m]: the sphere reaching t = k P_inf (k 1.8 perforation, 3 spall; Christiansen 1993).
    """
def cour_palais_penetration_depth(diameter: typing.SupportsFloat | typing.SupportsIndex, density: typing.SupportsFloat | typing.SupportsIndex, normal_speed: typing.SupportsFloat | typing.SupportsIndex, wall_density: typing.SupportsFloat | typing.SupportsIndex = 2713.0, brinell_hardness: typing.SupportsFloat | typing.SupportsIndex = 95.0, sound_speed: typing.SupportsFloat | typing.SupportsIndex = 5100.0) -> float:
    """
    Cour-Palais (1987) penetration depth P_inf [m] of a sphere (diameter m, density kg/m^3, normal speed m/s) in a semi-infinite wall (default Al 6061-T6).
    """
def critical_inclination() -> float:
    """
    acos(1/sqrt(5)) = 63.4349 deg [rad].
    """
def cylindrical_shadow(r_sat: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], r_sun: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], body_radius: typing.SupportsFloat | typing.SupportsIndex = 6378136.3) -> typing.Any:
    """
    Cylindrical shadow: 0 behind the body within its radius of the Sun line, else 1. r_sat and r_sun [m] are relative to the occulting body's centre, shape (3,) or (N, 3) (one r_sun row serves all); body_radius defaults to the Earth's 6378136.3 m (use constants moon_radius and r - r_moon for the Moon).
    """
def data_directory() -> str:
    """
    The folder satforge reads its data files from.
    """
def earth_angular_velocity(lod: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
    """
    Earth angular velocity [rad/s] for an excess length of day `lod` [s].
    """
def earth_rotation_angle(epoch: Epoch, eop: EopValues = ...) -> float:
    """
    Earth rotation angle [rad] (IERS TN 36 eq. 5.15).
    """
def eccentric_to_mean(eccentric_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Mean anomaly M = E - e sin E [rad], 0 <= e < 1.
    """
def eccentric_to_true(eccentric_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    True anomaly [rad] from the eccentric anomaly E [rad], 0 <= e < 1.
    """
def eclipse_fraction_circular(beta: typing.SupportsFloat | typing.SupportsIndex, a: typing.SupportsFloat | typing.SupportsIndex, radius: typing.SupportsFloat | typing.SupportsIndex = 6378136.3) -> float:
    """
    Fraction of a circular orbit of radius a [m] in the cylindrical shadow at beta [rad].
    """
def eme2000_to_gcrf(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], epoch: typing.Any, eop: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    eme2000_to_gcrf: values: one position (3,) [m] or state (6,) [m, m/s], or arrays (N, 3) / (N, 6); epoch: one Epoch or a sequence of N; eop: None (zeros), EopValues, or an EopTable evaluated at each epoch. Positions are rotated; states also get the Earth-rotation velocity term for ITRF. Returns the same shape.
    """
def equinoctial_to_cartesian(elements: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0, retrograde_factor: typing.SupportsInt | typing.SupportsIndex = 1) -> numpy.typing.NDArray[numpy.float64]:
    """
    States [m, m/s] of equinoctial elements [a, h, k, p, q, mean longitude], shape (6,) or (N, 6). gm: gravitational parameter [m^3/s^2] (default: EGM96 Earth, 3.986004415e14).
    """
def equinoctial_to_keplerian(elements: EquinoctialElements) -> KeplerianElements:
    """
    KeplerianElements of EquinoctialElements.
    """
def erosion_materials() -> list:
    """
    The shipped erosion-yield table (data/environment/erosion_yields.csv): dicts with key, name, yield [m^3/atom], density [kg/m^3], source.
    """
def expected_impacts(flux: typing.SupportsFloat | typing.SupportsIndex, area: typing.SupportsFloat | typing.SupportsIndex, duration: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    N = flux [m^-2 s^-1] x area [m^2] x duration [s].
    """
def format_omm_xml(messages: collections.abc.Sequence[Omm]) -> str:
    """
    OMMs as XML (several inside <ndm>).
    """
def format_tles(sets: collections.abc.Sequence[Tle]) -> str:
    """
    Element sets as text (3-line where named).
    """
def from_local_relative(frame: str | LocalFrame, chief: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], relative: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], mu: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> numpy.typing.NDArray[numpy.float64]:
    """
    Inertial state(s) of deputies from relative states in the chief's local frame (inverse of to_local_relative).
    """
def frozen_orbit_j2_j3(a: typing.SupportsFloat | typing.SupportsIndex, i: typing.SupportsFloat | typing.SupportsIndex, model: BrouwerLyddaneModel = ..., j3: typing.SupportsFloat | typing.SupportsIndex = -2.5326564853322355e-06) -> FrozenOrbit:
    """
    The J2/J3 frozen orbit (Cook 1966) of mean a [m] and i [rad].
    """
def gcrf_to_eme2000(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], epoch: typing.Any, eop: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    gcrf_to_eme2000: values: one position (3,) [m] or state (6,) [m, m/s], or arrays (N, 3) / (N, 6); epoch: one Epoch or a sequence of N; eop: None (zeros), EopValues, or an EopTable evaluated at each epoch. Positions are rotated; states also get the Earth-rotation velocity term for ITRF. Returns the same shape.
    """
def gcrf_to_eme2000_matrix() -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    GCRF -> EME2000 frame-bias rotation (~23 mas).
    """
def gcrf_to_itrf(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], epoch: typing.Any, eop: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    gcrf_to_itrf: values: one position (3,) [m] or state (6,) [m, m/s], or arrays (N, 3) / (N, 6); epoch: one Epoch or a sequence of N; eop: None (zeros), EopValues, or an EopTable evaluated at each epoch. Positions are rotated; states also get the Earth-rotation velocity term for ITRF. Returns the same shape.
    """
def gcrf_to_itrf_matrix(epoch: Epoch, eop: EopValues = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    GCRF -> ITRF rotation (IAU 2006/2000A, CIO based; ~40 us, ~0.3 us again at the same epoch).
    """
def gcrf_to_teme(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], epoch: typing.Any, eop: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    gcrf_to_teme: values: one position (3,) [m] or state (6,) [m, m/s], or arrays (N, 3) / (N, 6); epoch: one Epoch or a sequence of N; eop: None (zeros), EopValues, or an EopTable evaluated at each epoch. Positions are rotated; states also get the Earth-rotation velocity term for ITRF. Returns the same shape.
    """
def geodetic_to_itrf(lat_lon_h: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    [latitude, longitude [rad], height [m]] (3,) or (N, 3) on WGS-84 -> ITRF positions [m].
    """
def gravity_gradient_torque(gm: typing.SupportsFloat | typing.SupportsIndex, r_body: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], inertia: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    T = 3 mu / r^5 (r x J r) [N m] (Markley & Crassidis 2014 sec. 3.3.6.1).
    """
def gravity_gradient_worst_case(gm: typing.SupportsFloat | typing.SupportsIndex, radius: typing.SupportsFloat | typing.SupportsIndex, principal_moments: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], theta: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    3 mu / (2 r^3) |J_max - J_min| |sin 2 theta| [N m].
    """
def ground_track(mean: BrouwerMeanElements, start: Epoch, duration: typing.SupportsFloat | typing.SupportsIndex, step: typing.SupportsFloat | typing.SupportsIndex, model: BrouwerLyddaneModel = ...) -> numpy.typing.NDArray[numpy.float64]:
    """
    Ground track of mean elements (secular J2, Brouwer-Lyddane osculating, zero EOP): array (N, 4) of t [s], geodetic latitude, longitude [rad], height [m].
    """
def grun_flux(mass: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Grün et al. (1985) cumulative interplanetary meteoroid flux at 1 AU [m^-2 s^-1] of particles of mass >= `mass` [kg] on a one-sided randomly oriented plate (ECSS-E-ST-10-04C eq. 101). Valid 1e-21 kg (1e-18 g) to 0.1 kg.
    """
def hyperbolic_to_mean(hyperbolic_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Hyperbolic mean anomaly M = e sinh H - H [rad], e > 1.
    """
def hyperbolic_to_true(hyperbolic_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    True anomaly [rad] from the hyperbolic anomaly H [rad], e > 1.
    """
def inertial_to_local_matrix(frame: str | LocalFrame, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Inertial -> local rotation for a state [m, m/s] (6,): rows are the local axes.
    """
def itrf_to_gcrf(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], epoch: typing.Any, eop: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    itrf_to_gcrf: values: one position (3,) [m] or state (6,) [m, m/s], or arrays (N, 3) / (N, 6); epoch: one Epoch or a sequence of N; eop: None (zeros), EopValues, or an EopTable evaluated at each epoch. Positions are rotated; states also get the Earth-rotation velocity term for ITRF. Returns the same shape.
    """
def itrf_to_gcrf_matrix(epoch: Epoch, eop: EopValues = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    ITRF -> GCRF rotation.
    """
def itrf_to_geodetic(r_itrf: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    ITRF positions (3,) or (N, 3) [m] -> [latitude, longitude [rad], height [m]] on WGS-84 (Vermeille 2011 closed form, valid everywhere). Same shape as the input.
    """
def itrf_to_ned_matrix(r_itrf: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    ITRF -> north-east-down rotation at an ITRF position [m] (rows N, E, D; D along the inward normal).
    """
def itrf_to_teme(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], epoch: typing.Any, eop: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    itrf_to_teme: values: one position (3,) [m] or state (6,) [m, m/s], or arrays (N, 3) / (N, 6); epoch: one Epoch or a sequence of N; eop: None (zeros), EopValues, or an EopTable evaluated at each epoch. Positions are rotated; states also get the Earth-rotation velocity term for ITRF. Returns the same shape.
    """
def jb2008(mjd: typing.Any, sun_right_ascension: typing.Any, sun_declination: typing.Any, longitude: typing.Any, latitude: typing.Any, altitude: typing.Any, indices: Jb2008Indices) -> dict:
    """
    Every JB2008 output, with the inputs of jb2008_density: a dict with density [kg/m^3],
    exospheric_temperature (the reference routine's TEMP(1), Tl + dTc(Dst)) [K],
    profile_exospheric_temperature (Tinf of the profile, with the local dTc correction) [K],
    temperature at the position [K], and number_density [1/m^3] of N2, O2, O, Ar, He, H (last axis
    of length 6). Floats for scalar inputs, arrays otherwise (GIL released).
    """
def jb2008_density(mjd: typing.Any, sun_right_ascension: typing.Any, sun_declination: typing.Any, longitude: typing.Any, latitude: typing.Any, altitude: typing.Any, indices: Jb2008Indices) -> typing.Any:
    """
    JB2008 total mass density [kg/m^3] (Bowman et al. 2008, AIAA 2008-6438).
    
    mjd: UTC modified Julian date and fraction; sun_right_ascension, sun_declination [rad]; longitude:
    the position's right ascension [rad] (or the Earth-fixed longitudes of both the position and the
    Sun: only the hour angle enters); latitude [rad]; altitude [m], >= 90 km; indices: Jb2008Indices.
    Each of the six may be a number or an array (size 1 or N, broadcast); arrays give an array of
    the first array's shape, computed with the GIL released. ValueError for invalid inputs or heights
    below 90 km (naming the point's index).
    """
def keplerian_to_cartesian(elements: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> numpy.typing.NDArray[numpy.float64]:
    """
    States [x, y, z, vx, vy, vz] (m, m/s) of elements [p (m), e, i, raan, argp, nu (rad)], shape (6,) or (N, 6) (Vallado 4th ed., Algorithm 10). gm: gravitational parameter [m^3/s^2] (default: EGM96 Earth, 3.986004415e14).
    """
def keplerian_to_equinoctial(elements: KeplerianElements, retrograde_factor: typing.SupportsInt | typing.SupportsIndex = 1) -> EquinoctialElements:
    """
    EquinoctialElements of KeplerianElements (ellipses).
    """
def keplerian_to_modified_equinoctial(elements: KeplerianElements) -> ModifiedEquinoctialElements:
    """
    ModifiedEquinoctialElements of KeplerianElements (any conic, i < pi).
    """
def kozai_from_brouwer_mean_motion(n_brouwer: typing.SupportsFloat | typing.SupportsIndex, eccentricity: typing.SupportsFloat | typing.SupportsIndex, inclination: typing.SupportsFloat | typing.SupportsIndex, gravity: str | Sgp4Gravity = 'wgs72') -> float:
    """
    Kozai mean motion [rad/s] from a Brouwer mean motion [rad/s] (inverse, by iteration).
    """
def load_case(path: str) -> CaseSettings:
    """
    Loads a case file into a CaseSettings (its forces, spacecraft, environment and propagation as the
    settings classes propagate_numerical takes) without running it; InvalidInputError as validate_case.
    """
def load_case_text(yaml_text: str, name: str = '<python>') -> CaseSettings:
    """
    Loads a case given as YAML text (see load_case).
    """
def local_frame_angular_velocity(frame: str | LocalFrame, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], mu: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    Angular velocity [rad/s] (inertial axes) of the local frame for two-body motion (mu [m^3/s^2]).
    """
def local_time_of_ascending_node(epoch: Epoch, raan: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Local (true solar) time [h, 0..24) of the ascending node at raan [rad] at epoch.
    """
def magnetic_torque(dipole: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], field: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    m x B [N m].
    """
def magnetorquer_dipole(torque: typing.SupportsFloat | typing.SupportsIndex, field_min: typing.SupportsFloat | typing.SupportsIndex, margin: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
    """
    m = T (1 + margin) / B_min [A m^2] (IAC 2004 paper eq. 18).
    """
def make_mass_properties(mass: typing.SupportsFloat | typing.SupportsIndex, centre_of_mass: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], inertia_about_com: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> MassProperties:
    """
    Mass properties with principal moments and axes filled in.
    """
def make_panel(area: typing.SupportsFloat | typing.SupportsIndex, normal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], centre: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], drag_coefficient: typing.SupportsFloat | typing.SupportsIndex = 2.0, absorptivity: typing.SupportsFloat | typing.SupportsIndex = 1.0, specular_reflectivity: typing.SupportsFloat | typing.SupportsIndex = 0.0, diffuse_reflectivity: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Panel:
    """
    A validated panel (the normal is normalised). InvalidInputError on a bad area, normal or surface.
    """
def mean_motion(elements: KeplerianElements, gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> float:
    """
    Mean motion [rad/s]: sqrt(gm/|a|^3), or 2 sqrt(gm/p^3) for a parabola (e = 1).
    """
def mean_to_true(mean_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    True anomaly [rad] from the mean anomaly [rad] for any e >= 0.
    """
def meteoroid_environment(altitude: typing.SupportsFloat | typing.SupportsIndex, spacecraft_speed: typing.SupportsFloat | typing.SupportsIndex, bin_width: typing.SupportsFloat | typing.SupportsIndex = 100.0) -> MeteoroidEnvironment:
    """
    The meteoroid environment at `altitude` [m] for a spacecraft speed [m/s] (SSP 30425 speeds, Öpik focusing, ECSS shielding, direction-mean motion factor).
    """
def modified_equinoctial_to_cartesian(elements: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> numpy.typing.NDArray[numpy.float64]:
    """
    States [m, m/s] of modified equinoctial elements [p, f, g, h, k, L], shape (6,) or (N, 6). gm: gravitational parameter [m^3/s^2] (default: EGM96 Earth, 3.986004415e14).
    """
def modified_equinoctial_to_keplerian(elements: ModifiedEquinoctialElements) -> KeplerianElements:
    """
    KeplerianElements of ModifiedEquinoctialElements.
    """
def moon_ecliptic_meeus(epoch: Epoch) -> tuple[float, float, float]:
    """
    (longitude [rad], latitude [rad], distance [m]) of the Moon, mean ecliptic and equinox of date, Meeus (1998) ch. 47.
    """
def moon_position_low_precision(epoch: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Geocentric Moon [m], GCRF, Montenbruck & Gill (2000) eqs. 3.46-3.47; worst 5.0 arcmin, 500 km vs DE421 over 2000-2050. (3,) or (N, 3).
    """
def moon_position_meeus(epoch: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Geocentric Moon [m], GCRF, Meeus (1998) ch. 47; worst 15.6 arcsec, 11.6 km vs DE421 over 2000-2050. (3,) or (N, 3).
    """
def nasa91_flux(diameter: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], altitude: typing.SupportsFloat | typing.SupportsIndex, inclination: typing.SupportsFloat | typing.SupportsIndex, year: typing.SupportsFloat | typing.SupportsIndex, solar_flux: typing.SupportsFloat | typing.SupportsIndex, clamp_low_inclination: bool = False, surface_factor: typing.SupportsFloat | typing.SupportsIndex = 1.0, mass_growth_rate: typing.SupportsFloat | typing.SupportsIndex = 0.05, fragment_growth_rate: typing.SupportsFloat | typing.SupportsIndex = 0.02) -> typing.Any:
    """
    NASA-91 (Kessler et al. 1991) cumulative debris flux [m^-2 s^-1] of diameter >= `diameter` [m] at `altitude` [m] (200-2000 km), `inclination` [rad] (28.5-120 deg, or below with clamp_low_inclination), decimal `year` (>= 1988), `solar_flux` S = F10.7 of year - 1 [sfu]; surface_factor 1 tumbling plate, 4 sphere cross-section; growth rates p and q (q' = 0.04 after 2011).
    """
def orbital_period(elements: KeplerianElements, gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> float:
    """
    Orbital period [s] of an ellipse (ValueError for e >= 1).
    """
def osculating_to_brouwer_mean(osculating: KeplerianElements, model: BrouwerLyddaneModel = ..., settings: BrouwerMeanIterationSettings = ...) -> BrouwerMeanElements:
    """
    Brouwer-Lyddane mean elements of osculating KeplerianElements, by fixed-point iteration (PropagationError naming the input and residual if it does not converge).
    """
def parabolic_to_mean(parabolic_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Parabolic mean anomaly M = B + B^3/3 [rad] (Barker's equation).
    """
def parabolic_to_true(parabolic_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    True anomaly 2 atan(B) [rad] from the parabolic anomaly B [-].
    """
def parse_omm_kvn(text: str) -> list[Omm]:
    """
    Every OMM of a KVN text (ValueError naming line, key, value and what was expected).
    """
def parse_omm_xml(text: str) -> list[Omm]:
    """
    Every OMM of an XML text (<omm> or <ndm> of <omm>).
    """
def parse_tle(line1: str, line2: str, name: str = '', verify_checksum: bool = True) -> Tle:
    """
    Parses one element set; every field is validated (ValueError naming line, columns, field, text and what was expected). Alpha-5 catalogue numbers accepted.
    """
def parse_tles(text: str, verify_checksum: bool = True) -> list[Tle]:
    """
    Reads many element sets (2-line or 3-line with names) from text.
    """
def particle_kinetic_energy(mass: typing.SupportsFloat | typing.SupportsIndex, speed: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    m v^2 / 2 [J] for mass [kg] and speed [m/s].
    """
def penumbra_g(r_sat: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], r_sun: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], body_radius: typing.SupportsFloat | typing.SupportsIndex = 6378136.3, sun_radius: typing.SupportsFloat | typing.SupportsIndex = 695700000.0) -> typing.Any:
    """
    Penumbra event function [rad]: separation - (body radius + Sun radius); < 0 while any of the Sun is hidden. r_sat and r_sun [m] are relative to the occulting body's centre, shape (3,) or (N, 3) (one r_sun row serves all); body_radius defaults to the Earth's 6378136.3 m (use constants moon_radius and r - r_moon for the Moon).
    """
def periapsis_radius(elements: KeplerianElements) -> float:
    """
    Periapsis radius p / (1 + e) [m].
    """
def probability_of_no_impact(expected: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Poisson exp(-N).
    """
def propagate_case(case: CaseSettings, times: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> dict:
    """
    Propagates a CaseSettings (satforge.load_case, possibly changed) with the case's own propagator
    (propagation.propagator: kepler, j2_secular, sgp4 or numerical with its forces, spacecraft,
    environment and events) and Earth orientation, as a case run does, over `times` [s since the case
    epoch, ascending]: a dict with times and GCRF states (N, 6) [m, m/s] (ending early where the
    propagator stopped), events, stopped_by_event, end_note, propagator (one line) and notes (the
    force model for numerical). The settings are checked first, as a case file's (InvalidInputError).
    """
def propagate_kepler(state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], dt: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> numpy.typing.NDArray[numpy.float64]:
    """
    Two-body state(s) [x, y, z, vx, vy, vz] (m, m/s) a time dt [s] after `state` (shape (6,)): dt scalar -> (6,), dt of shape (N,) -> (N, 6). Universal variables (Vallado 4th ed., Algorithm 8), every conic, any time span. gm [m^3/s^2] defaults to EGM96 Earth (3.986004415e14). Raises ValueError for invalid input, RuntimeError (propagation_error) if the iteration fails. The GIL is released during the computation.
    """
def propagate_numerical(start: Epoch, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], times: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], *, forces: ForceSettings | None = None, spacecraft: SpacecraftSettings | None = None, environment: EnvironmentSettings | None = None, propagation: PropagationSettings | None = None, events: list | None = None, gravity: str | None = None, degree: typing.SupportsInt | typing.SupportsIndex | None = None, order: typing.SupportsInt | typing.SupportsIndex | None = None, gravity_file: str | None = None, drag: bool | None = None, atmosphere: str | None = None, srp: bool | None = None, shadow: str | None = None, third_bodies: collections.abc.Sequence[str] | None = None, relativity: bool | None = None, mass: typing.SupportsFloat | typing.SupportsIndex | None = None, drag_area: typing.SupportsFloat | typing.SupportsIndex | None = None, drag_coefficient: typing.SupportsFloat | typing.SupportsIndex | None = None, srp_area: typing.SupportsFloat | typing.SupportsIndex | None = None, reflectivity_coefficient: typing.SupportsFloat | typing.SupportsIndex | None = None, equations: str | None = None, position_tolerance: typing.SupportsFloat | typing.SupportsIndex | None = None, eop: str | None = None, space_weather: _atmosphere.SpaceWeather = None, solar_pressure: typing.SupportsFloat | typing.SupportsIndex | None = None, shadow_earth_radius: typing.SupportsFloat | typing.SupportsIndex | None = None, ephemeris: str | None = None) -> dict:
    """
    Numerical orbit propagation (CVODE Adams) from `start` (Epoch) and a GCRF state (6,) [m, m/s] over
    `times` (N,) [s since start, increasing], with the settings a case file gives: forces (a ForceSettings),
    spacecraft (a SpacecraftSettings), environment (an EnvironmentSettings: atmosphere and space weather)
    and propagation (a PropagationSettings: its equations, position_tolerance, eop and events; its
    propagator, duration and step are not read), each default-constructed when not given. The case
    propagator makes the same call: the same settings give the same states.
    Every further keyword given (not None) replaces one field of those settings:
    forces: gravity 'point_mass' | 'zonal' (degree 2..6) | 'egm96' | 'jgm3' (default egm96) to degree/order
    (default 2/0), or the ICGEM .gfc file `gravity_file` to degree/order; drag (default False); srp (default
    False; shadow 'none' | 'cylindrical' | 'conical' (default); solar_pressure at 1 au [N/m^2], default
    1361 W/m^2 / c; shadow_earth_radius [m], default 6378136.3, also that of the umbra/penumbra events);
    third_bodies ['sun', 'moon']; relativity; ephemeris of the Sun and Moon (third bodies, SRP,
    Harris-Priester drag, eclipse events): 'de421' (default, the shipped extract, 2000-2050), 'analytic' or
    the path of a JPL SPK file (e.g. a DE440 extract). spacecraft: mass [kg] (default 100), drag_area [m^2]
    (1), drag_coefficient (2.2), srp_area [m^2] (1), reflectivity_coefficient (1.3). environment:
    atmosphere (one of satforge.atmosphere.model_names, default exponential), space_weather (a
    satforge.atmosphere.SpaceWeather, default the shipped file). propagation: equations 'equinoctial'
    (default) | 'cowell' | 'encke', position_tolerance [m] (default 1e-5), eop 'default' | 'none' | a file,
    and events, which replace the propagation's: names 'ascending_node', 'descending_node', 'node',
    'periapsis', 'apoapsis', 'apsis', 'umbra', 'penumbra', ('altitude', metres), EventSettings (heights,
    dates, manoeuvres, with direction and stop, checked as a case file's), or {'g': g(t_tai_seconds,
    state) -> float, 'direction': 'increasing' | 'decreasing' | 'both', 'stop': bool, 'name': str}.
    Returns a dict: times, states (N, 6), masses, events [{name, t, epoch, increasing, state, mass}],
    statistics, stopped_by_event, final_time, final_state, force_model (a description per term). The GIL
    is released while integrating.
    """
def raan_from_local_time_of_ascending_node(epoch: Epoch, ltan_hours: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    RAAN [rad] whose ascending node is at local (true solar) time ltan_hours [h] at epoch.
    """
def read_omm_file(path: str) -> list[Omm]:
    """
    Reads an OMM file, KVN or XML.
    """
def read_tle_file(path: str, verify_checksum: bool = True) -> list[Tle]:
    """
    Reads a TLE file (errors name path:line:column).
    """
def render_case_report(path: str, format: str = 'text') -> str:
    """
    Runs a case file and returns its report rendered as text, markdown or json.
    """
def repeat_ground_tracks(min_altitude: typing.SupportsFloat | typing.SupportsIndex, max_altitude: typing.SupportsFloat | typing.SupportsIndex, max_days: typing.SupportsInt | typing.SupportsIndex = 3, e: typing.SupportsFloat | typing.SupportsIndex = 0.0, inclination: typing.SupportsFloat | typing.SupportsIndex | None = None, model: BrouwerLyddaneModel = ...) -> list[RepeatGroundTrack]:
    """
    Every repeat ground track (k coprime to m, m = 1..max_days) with altitude in [min, max] [m], by altitude.
    """
def rotation_matrix(from_frame: str | Frame, to_frame: str | Frame, epoch: Epoch, eop: EopValues = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    3x3 position rotation r_to = M r_from at `epoch`.
    """
def run_case(path: str) -> dict:
    """
    Runs a case file and returns its report as a dict: title, case_file, notes, and sections
    (id, title, scalars [{id, name, value, unit, note}], tables {name: {columns [(name, unit)],
    column_ids, data {column: numpy array or list}}}, notes). Units are those of the report (km,
    km/s, deg, s); the ids are the machine ids of summary.json (docs/report-ids.md).
    """
def run_case_settings(case: CaseSettings) -> dict:
    """
    Runs a loaded (and possibly changed) CaseSettings and returns its report (see run_case); the
    settings are checked as a case file's (InvalidInputError).
    """
def run_case_text(yaml_text: str, name: str = '<python>') -> dict:
    """
    Runs a case given as YAML text (see run_case).
    """
def rv2coe_auxiliary_angles(state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> tuple[float, float, float]:
    """
    (argument of latitude, true longitude of periapsis, true longitude) [rad] of a state, as Vallado's RV2COE prints them (4th ed., Algorithm 9, Example 2-5).
    """
def set_data_directory(folder: str) -> None:
    """
    Overrides data_directory() for this process ('' removes the override).
    """
def size_momentum_unloading(momentum: typing.SupportsFloat | typing.SupportsIndex, unloading_time: typing.SupportsFloat | typing.SupportsIndex, disturbance_torque: typing.SupportsFloat | typing.SupportsIndex, field_min: typing.SupportsFloat | typing.SupportsIndex, margin: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> UnloadingSizing:
    """
    T_W = H / dt and m = (T_d + T_W)(1 + margin) / B_min (IAC 2004 paper eqs. 19-20).
    """
def size_reaction_wheel(disturbance_torque: typing.SupportsFloat | typing.SupportsIndex, secular_torque: typing.SupportsFloat | typing.SupportsIndex, cyclic_momentum: typing.SupportsFloat | typing.SupportsIndex, orbit_period: typing.SupportsFloat | typing.SupportsIndex, momentum_capacity: typing.SupportsFloat | typing.SupportsIndex, torque_margin: typing.SupportsFloat | typing.SupportsIndex = 0.0, momentum_margin: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> WheelSizing:
    """
    Required torque, momentum per orbit and time to saturation (IAC 2004 paper eq. 15).
    """
def solar_radiation_load(panels: collections.abc.Sequence[Panel], reference: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], sun_body: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], pressure: typing.SupportsFloat | typing.SupportsIndex) -> PanelLoad:
    """
    Radiation force on flat panels with absorbed, specular and diffuse fractions (Montenbruck & Gill 2000 sec. 3.4.2); sun_body towards the Sun, pressure [N/m^2].
    """
def solve_kepler_elliptic(mean_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Eccentric anomaly E [rad] solving M = E - e sin E, 0 <= e < 1 (Markley starter, bracketed Halley; implied error <= 4 eps |E|).
    """
def solve_kepler_hyperbolic(mean_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Hyperbolic anomaly H [rad] solving M = e sinh H - H, e > 1.
    """
def solve_kepler_parabolic(mean_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Parabolic anomaly B solving Barker's equation M = B + B^3/3 (closed form).
    """
def solve_repeat_ground_track(revolutions: typing.SupportsInt | typing.SupportsIndex, days: typing.SupportsInt | typing.SupportsIndex, e: typing.SupportsFloat | typing.SupportsIndex = 0.0, inclination: typing.SupportsFloat | typing.SupportsIndex | None = None, model: BrouwerLyddaneModel = ...) -> RepeatGroundTrack:
    """
    The repeat ground track of k revolutions in m nodal days; inclination [rad] or None (sun-synchronous).
    """
def specific_energy(elements: KeplerianElements, gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> float:
    """
    Specific orbital energy -gm (1 - e^2) / (2 p) [m^2/s^2].
    """
def sphere_diameter(mass: typing.SupportsFloat | typing.SupportsIndex, density: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Diameter [m] of a sphere of mass [kg].
    """
def sphere_mass(diameter: typing.SupportsFloat | typing.SupportsIndex, density: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    pi/6 rho d^3 [kg] (d in m, rho in kg/m^3).
    """
def state_to_brouwer_mean(state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], model: BrouwerLyddaneModel = ..., settings: BrouwerMeanIterationSettings = ...) -> BrouwerMeanElements:
    """
    Brouwer-Lyddane mean elements of an osculating Cartesian state [m, m/s].
    """
def sun_position_low_precision(epoch: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Geocentric Sun [m], GCRF, Montenbruck & Gill (2000) eqs. 3.38-3.45 with the perihelion motion term; worst 0.60 arcmin, 8.2e-5 in distance vs DE421 over 2000-2050. (3,) or (N, 3).
    """
def sun_right_ascension(epoch: Epoch) -> float:
    """
    The Sun's GCRF right ascension [rad] (analytic Sun of bodies/).
    """
def sun_synchronous_inclination(a: typing.SupportsFloat | typing.SupportsIndex, e: typing.SupportsFloat | typing.SupportsIndex = 0.0, model: BrouwerLyddaneModel = ...) -> float:
    """
    Mean inclination [rad] making mean (a [m], e) sun-synchronous under first-order J2 (cos i = -(dW/dt)_sso / (3/2 n J2 (R/p)^2)). DomainError when none exists (a above ~12,350 km).
    """
def sun_synchronous_semi_major_axis(i: typing.SupportsFloat | typing.SupportsIndex, e: typing.SupportsFloat | typing.SupportsIndex = 0.0, model: BrouwerLyddaneModel = ...) -> float:
    """
    Mean semi-major axis [m] of a sun-synchronous orbit of mean inclination i [rad] > 90 deg.
    """
def teme_to_gcrf(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], epoch: typing.Any, eop: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    teme_to_gcrf: values: one position (3,) [m] or state (6,) [m, m/s], or arrays (N, 3) / (N, 6); epoch: one Epoch or a sequence of N; eop: None (zeros), EopValues, or an EopTable evaluated at each epoch. Positions are rotated; states also get the Earth-rotation velocity term for ITRF. Returns the same shape.
    """
def teme_to_itrf(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], epoch: typing.Any, eop: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    teme_to_itrf: values: one position (3,) [m] or state (6,) [m, m/s], or arrays (N, 3) / (N, 6); epoch: one Epoch or a sequence of N; eop: None (zeros), EopValues, or an EopTable evaluated at each epoch. Positions are rotated; states also get the Earth-rotation velocity term for ITRF. Returns the same shape.
    """
def teme_to_itrf_matrix(epoch: Epoch, eop: EopValues = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    TEME -> ITRF rotation (GMST 1982 and polar motion, AIAA 2006-6753).
    """
def tle_checksum(line: str) -> int:
    """
    Modulo-10 checksum of a TLE line's first 68 columns.
    """
def to_local_relative(frame: str | LocalFrame, chief: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], deputy: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], mu: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> numpy.typing.NDArray[numpy.float64]:
    """
    Relative state(s) (6,) or (N, 6) [m, m/s] of deputies in the chief's local frame (rotating with it, two-body angular velocity).
    """
def torque_history(epochs: collections.abc.Sequence[Epoch], states: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], panels: collections.abc.Sequence[Panel], mass: MassProperties, *, attitude: str = 'nadir', sun_axis: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., residual_dipole: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., atmosphere: str = 'us1976', field: bool = True, solar_pressure: typing.SupportsFloat | typing.SupportsIndex = 4.53980733564685e-06, eclipse: bool = True, gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0) -> dict:
    """
    The four disturbance torques [N m] in body axes along GCRF states (N, 6) at `epochs` for an attitude
    profile (nadir, inertial = GCRF axes, sun_pointing with `sun_axis`): a dict of (N, 3) arrays
    aerodynamic, solar_radiation, gravity_gradient, magnetic, total, and (N,) times [s], density
    [kg/m^3], sunlit_fraction, field_magnitude [T]. atmosphere: a model name without parameters
    ('' for none; nrlmsise00 reads the shipped space-weather file);
    field: IGRF-14 for the residual dipole (attitude/torque_history.hpp).
    """
def torque_statistics(times: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], torques: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], period: typing.SupportsFloat | typing.SupportsIndex) -> TorqueStatistics:
    """
    Max, RMS, secular and cyclic parts of a torque history (N,) x (N, 3) over whole orbits of `period` [s].
    """
def transform(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], from_frame: str | Frame, to_frame: str | Frame, epoch: typing.Any, eop: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    Transforms between any two frames. values: one position (3,) [m] or state (6,) [m, m/s], or arrays (N, 3) / (N, 6); epoch: one Epoch or a sequence of N; eop: None (zeros), EopValues, or an EopTable evaluated at each epoch. Positions are rotated; states also get the Earth-rotation velocity term for ITRF. Returns the same shape.
    """
def true_to_eccentric(true_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Eccentric anomaly E [rad] from the true anomaly [rad], 0 <= e < 1 (revolution count kept).
    """
def true_to_hyperbolic(true_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Hyperbolic anomaly H [rad] from the true anomaly [rad] (inside the asymptotes), e > 1.
    """
def true_to_mean(true_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Mean anomaly [rad] from the true anomaly [rad] for any e >= 0 (Barker's for e == 1).
    """
def true_to_parabolic(true_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Parabolic anomaly B = tan(nu/2) [-] from the true anomaly [rad].
    """
def umbra_g(r_sat: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], r_sun: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], body_radius: typing.SupportsFloat | typing.SupportsIndex = 6378136.3, sun_radius: typing.SupportsFloat | typing.SupportsIndex = 695700000.0) -> typing.Any:
    """
    Umbra event function [rad]: separation - (body radius - Sun radius); < 0 in umbra. r_sat and r_sun [m] are relative to the occulting body's centre, shape (3,) or (N, 3) (one r_sun row serves all); body_radius defaults to the Earth's 6378136.3 m (use constants moon_radius and r - r_moon for the Moon).
    """
def validate_case(path: str) -> str:
    """
    Loads and checks a case file without running it; returns the case name.
    Raises InvalidInputError (a ValueError) naming file:line:column, key, value and what was expected.
    """
def walker_constellation(pattern: str, semi_major_axis: typing.SupportsFloat | typing.SupportsIndex, inclination: typing.SupportsFloat | typing.SupportsIndex | None = None, star: bool = False, raan0: typing.SupportsFloat | typing.SupportsIndex = 0.0, argument_of_latitude0: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> list[WalkerSatellite]:
    """
    Every satellite of the Walker pattern 'i:t/p/f' (i in deg) or 't/p/f' with inclination [rad] (Walker 1984): a list of WalkerSatellite with circular mean elements.
    """
def worst_case_torques(panels: collections.abc.Sequence[Panel], mass: MassProperties, *, orbit_radius: typing.SupportsFloat | typing.SupportsIndex, density: typing.SupportsFloat | typing.SupportsIndex, speed: typing.SupportsFloat | typing.SupportsIndex, velocity_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., drag_area: typing.SupportsFloat | typing.SupportsIndex = 0.0, solar_pressure: typing.SupportsFloat | typing.SupportsIndex = 4.53980733564685e-06, sun_direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., srp_area: typing.SupportsFloat | typing.SupportsIndex = 0.0, gravity_gradient_angle: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, field_max: typing.SupportsFloat | typing.SupportsIndex = 0.0, residual_dipole: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., gm: typing.SupportsFloat | typing.SupportsIndex = 398600441500000.0, normal_arm: bool = False) -> WorstCaseBudget:
    """
    The worst-case hand budget (attitude/worst_case_torques.hpp); zero directions are searched.
    """
CIRCULAR_ECCENTRICITY_THRESHOLD: float = 1e-12
EQUATORIAL_INCLINATION_THRESHOLD: float = 1e-12
SECONDS_PER_JULIAN_YEAR: float = 31557600.0
__version__: str = '0.1.0'
sun_synchronous_node_rate: float = 1.9909865927683785e-07
