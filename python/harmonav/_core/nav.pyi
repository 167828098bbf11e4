"""
Worlds, the simulated camera and the navigation loop
"""
from __future__ import annotations
import collections.abc
import harmonav._core.control
import harmonav._core.robot
import harmonav._core.sim
import harmonav._core.vision
import numpy
import numpy.typing
import typing
__all__: list[str] = ['CallAnswer', 'CellState', 'DriveResult', 'Feedback', 'FloorMap', 'FloorMapParams', 'FloorModel', 'FloorStyle', 'GridPlanner', 'GridPlannerParams', 'GuardParams', 'LightStyle', 'LookParams', 'LookRecord', 'MapSnapshot', 'Motion', 'MotionKind', 'MoverParams', 'NavConfig', 'NavParams', 'NavResult', 'Navigator', 'Obstacle', 'Outcome', 'PairSettings', 'PassageCheck', 'PlanParams', 'PlannerKind', 'PlatformCall', 'RenderParams', 'Renderer', 'RobotSetup', 'Shape', 'SimulatedPlatform', 'SteppedPilot', 'TrackParams', 'TurnMode', 'World', 'apply_pair_settings', 'barn_score', 'base_config', 'check_passage', 'config_for', 'load_robot_setup', 'load_world', 'pair_settings', 'robot_mismatch', 'robot_of', 'robot_setup_from_json', 'save_world', 'settings_from_metadata', 'world_from_json', 'world_mission', 'world_to_json']
class Shape:
    """
    Members:
    
      cylinder
    
      box
    """
    __members__: typing.ClassVar[dict[str, Shape]]
    box: typing.ClassVar[Shape]
    cylinder: typing.ClassVar[Shape]
    @typing.overload
    def __eq__(self, other: Shape) -> bool:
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
    def __ne__(self, other: Shape) -> bool:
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
class MotionKind:
    """
    Members:
    
      none
    
      line
    
      circle
    """
    __members__: typing.ClassVar[dict[str, MotionKind]]
    circle: typing.ClassVar[MotionKind]
    line: typing.ClassVar[MotionKind]
    none: typing.ClassVar[MotionKind]
    @typing.overload
    def __eq__(self, other: MotionKind) -> bool:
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
    def __ne__(self, other: MotionKind) -> bool:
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
class Motion:
    """
    How an obstacle moves
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['kind', 'to', 'centre', 'speed', 'clockwise']
    clockwise: bool
    kind: MotionKind
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, kind: MotionKind = ..., to: numpy.ndarray = ..., centre: numpy.ndarray = ..., speed: float = 0.0, clockwise: bool = False) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            kind: see the attribute
            to: line: far end [m]
            centre: circle: centre [m]
            speed: [m/s]
            clockwise: see the attribute
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    @property
    def centre(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        circle: centre [m]
        """
    @centre.setter
    def centre(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        [m/s]
        """
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def to(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        line: far end [m]
        """
    @to.setter
    def to(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class Obstacle:
    """
    A cylinder or a box standing on the floor
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['shape', 'position', 'radius', 'size', 'yaw', 'height', 'colour', 'stripes', 'motion']
    motion: Motion
    shape: Shape
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, shape: Shape = ..., position: numpy.ndarray = ..., radius: float = 0.1, size: numpy.ndarray = ..., yaw: float = 0.0, height: float = 0.8, colour: list = ..., stripes: float = 0.25, motion: Motion = ...) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            shape: see the attribute
            position: [m]
            radius: [m]
            size: box lengths [m]
            yaw: [rad]
            height: [m]
            colour: (b, g, r)
            stripes: see the attribute
            motion: see the attribute
        """
    def __repr__(self) -> str:
        ...
    def distance(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
        """
        The distance [m] from the floor point (x, y) to the obstacle's outline at the time t [s] (< 0 inside).
        """
    def position_at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        The obstacle's centre at the time t [s] (its motion).
        """
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    @property
    def colour(self) -> typing.Annotated[list[int], "FixedSize(3)"]:
        """
        (b, g, r)
        """
    @colour.setter
    def colour(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def height(self) -> float:
        """
        [m]
        """
    @height.setter
    def height(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [m]
        """
    @position.setter
    def position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        [m]
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def size(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        box lengths [m]
        """
    @size.setter
    def size(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def stripes(self) -> float:
        ...
    @stripes.setter
    def stripes(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw(self) -> float:
        """
        [rad]
        """
    @yaw.setter
    def yaw(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FloorStyle:
    """
    Floor texture
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['colour', 'colour2', 'tile', 'grain', 'noise']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, colour: list = ..., colour2: list = ..., tile: float = 0.5, grain: float = 0.02, noise: float = 6.0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            colour: see the attribute
            colour2: see the attribute
            tile: [m]
            grain: [m]
            noise: see the attribute
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    @property
    def colour(self) -> typing.Annotated[list[int], "FixedSize(3)"]:
        ...
    @colour.setter
    def colour(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def colour2(self) -> typing.Annotated[list[int], "FixedSize(3)"]:
        ...
    @colour2.setter
    def colour2(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def grain(self) -> float:
        """
        [m]
        """
    @grain.setter
    def grain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise(self) -> float:
        ...
    @noise.setter
    def noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tile(self) -> float:
        """
        [m]
        """
    @tile.setter
    def tile(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LightStyle:
    """
    The world's lighting, on top of the camera's own
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['gain', 'variation', 'period', 'noise']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, gain: float = 1.0, variation: float = 0.0, period: float = 20.0, noise: float = 0.0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            gain: brightness factor
            variation: relative amplitude of a slow brightness change
            period: [s]
            noise: sensor noise [grey levels]
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    @property
    def gain(self) -> float:
        """
        brightness factor
        """
    @gain.setter
    def gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise(self) -> float:
        """
        sensor noise [grey levels]
        """
    @noise.setter
    def noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def period(self) -> float:
        """
        [s]
        """
    @period.setter
    def period(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def variation(self) -> float:
        """
        relative amplitude of a slow brightness change
        """
    @variation.setter
    def variation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PassageCheck:
    """
    Whether the footprint gets from the start to the goal
    """
    def __repr__(self) -> str:
        ...
    @property
    def length(self) -> float:
        """
        of the shortest way [m]
        """
    @property
    def narrowest(self) -> float:
        """
        least clearance beyond the radius along it [m]
        """
    @property
    def passable(self) -> bool:
        ...
class World:
    """
    A world: floor, obstacles, start and goal
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['name', 'start', 'goal', 'goal_tolerance', 'obstacles', 'floor', 'sky', 'light', 'reference_path_length']
    floor: FloorStyle
    light: LightStyle
    name: str
    start: harmonav._core.sim.Pose
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, name: str = 'world', start: harmonav._core.sim.Pose = ..., goal: numpy.ndarray = ..., goal_tolerance: float = 0.3, obstacles: list = ..., floor: FloorStyle = ..., sky: list = ..., light: LightStyle = ..., reference_path_length: float = ...) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            name: see the attribute
            start: see the attribute
            goal: [m]
            goal_tolerance: [m]
            obstacles: see the attribute
            floor: see the attribute
            sky: see the attribute
            light: see the attribute
            reference_path_length: [m] (NaN: unknown)
        """
    def __repr__(self) -> str:
        ...
    def bounds(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    def clearance(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
        """
        The distance [m] from the floor point (x, y) to the nearest obstacle at the time t [s].
        """
    def nearest(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> int:
        """
        The index of the obstacle nearest the floor point (x, y) at the time t [s] (-1: none).
        """
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def save(self, path: str) -> None:
        """
        Writes the world file to `path`.
        """
    def to_json(self, indent: typing.SupportsInt | typing.SupportsIndex = 2) -> str:
        """
        The world file's text (format harmonav.world); indent: spaces (-1: one line).
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [m]
        """
    @goal.setter
    def goal(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def goal_tolerance(self) -> float:
        """
        [m]
        """
    @goal_tolerance.setter
    def goal_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def obstacles(self) -> list[Obstacle]:
        ...
    @obstacles.setter
    def obstacles(self, arg0: collections.abc.Sequence[Obstacle]) -> None:
        ...
    @property
    def reference_path_length(self) -> float:
        """
        [m] (NaN: unknown)
        """
    @reference_path_length.setter
    def reference_path_length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sky(self) -> typing.Annotated[list[int], "FixedSize(3)"]:
        ...
    @sky.setter
    def sky(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
class RenderParams:
    """
    The simulated camera
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['noise_std', 'light_gain', 'light_variation', 'light_period', 'max_range', 'ambient', 'seed']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, noise_std: float = 0.0, light_gain: float = 1.0, light_variation: float = 0.0, light_period: float = 20.0, max_range: float = 30.0, ambient: float = 0.55, seed: int = 7) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            noise_std: see the attribute
            light_gain: see the attribute
            light_variation: see the attribute
            light_period: [s]
            max_range: [m]
            ambient: see the attribute
            seed: see the attribute
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def ambient(self) -> float:
        ...
    @ambient.setter
    def ambient(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def light_gain(self) -> float:
        ...
    @light_gain.setter
    def light_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def light_period(self) -> float:
        """
        [s]
        """
    @light_period.setter
    def light_period(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def light_variation(self) -> float:
        ...
    @light_variation.setter
    def light_variation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_range(self) -> float:
        """
        [m]
        """
    @max_range.setter
    def max_range(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_std(self) -> float:
        ...
    @noise_std.setter
    def noise_std(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class Renderer:
    """
    Renders the robot camera's view of a world. render() releases the GIL; a Renderer is safe
    to share: concurrent calls take turns (it reuses per-pixel buffers, so a frame allocates
    nothing), each getting the frame a private Renderer gives. One per thread renders in parallel.
    """
    @staticmethod
    def floor_colour(style: FloorStyle, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[list[int], "FixedSize(3)"]:
        """
        The colour of the floor of FloorStyle `style` at the floor point (x, y) [m].
        """
    def __init__(self, camera: harmonav._core.vision.CameraModel, params: RenderParams = ...) -> None:
        """
        camera: the model rendered through; params: noise, lighting, range and seed (RenderParams).
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def render(self, world: World, pose: harmonav._core.sim.Pose, t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> numpy.typing.NDArray[numpy.uint8]:
        """
        The BGR frame (H x W x 3 uint8) of `world` seen from the robot's `pose` at the time t [s].
        """
class FloorMapParams:
    """
    The floor map accumulated from frames, read along ground rays
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['resolution', 'margin', 'grow_step', 'max_range', 'occupied_range', 'sample_spacing', 'obstacle_depth', 'hit', 'miss', 'clamp', 'patterned_foot_pixels']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, resolution: float = 0.05, margin: float = 3.0, grow_step: float = 2.0, max_range: float = 3.5, occupied_range: float = 3.0, sample_spacing: float = 0.025, obstacle_depth: float = 0.0, hit: float = 0.9, miss: float = 0.4, clamp: float = 4.0, patterned_foot_pixels: int = 3) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            resolution: [m]
            margin: first extent around the start and the goal [m]
            grow_step: the map grows by at least this [m]
            max_range: floor seen farther is not used [m]
            occupied_range: obstacle feet farther are not mapped [m]
            sample_spacing: ground samples along and between rays [m]
            obstacle_depth: floor behind a foot also occupied [m]
            hit: see the attribute
            miss: see the attribute
            clamp: see the attribute
            patterned_foot_pixels: on a floor found patterned, a ray's obstacle foot needs this many non-floor pixels in a row (elsewhere two)
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def clamp(self) -> float:
        ...
    @clamp.setter
    def clamp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def grow_step(self) -> float:
        """
        the map grows by at least this [m]
        """
    @grow_step.setter
    def grow_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hit(self) -> float:
        ...
    @hit.setter
    def hit(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def margin(self) -> float:
        """
        first extent around the start and the goal [m]
        """
    @margin.setter
    def margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_range(self) -> float:
        """
        floor seen farther is not used [m]
        """
    @max_range.setter
    def max_range(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def miss(self) -> float:
        ...
    @miss.setter
    def miss(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def obstacle_depth(self) -> float:
        """
        floor behind a foot also occupied [m]
        """
    @obstacle_depth.setter
    def obstacle_depth(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def occupied_range(self) -> float:
        """
        obstacle feet farther are not mapped [m]
        """
    @occupied_range.setter
    def occupied_range(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def patterned_foot_pixels(self) -> int:
        """
        on a floor found patterned, a ray's obstacle foot needs this many non-floor pixels in a row (elsewhere two)
        """
    @patterned_foot_pixels.setter
    def patterned_foot_pixels(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def resolution(self) -> float:
        """
        [m]
        """
    @resolution.setter
    def resolution(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sample_spacing(self) -> float:
        """
        ground samples along and between rays [m]
        """
    @sample_spacing.setter
    def sample_spacing(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CellState:
    """
    Members:
    
      unknown
    
      free
    
      occupied
    """
    __members__: typing.ClassVar[dict[str, CellState]]
    free: typing.ClassVar[CellState]
    occupied: typing.ClassVar[CellState]
    unknown: typing.ClassVar[CellState]
    @typing.overload
    def __eq__(self, other: CellState) -> bool:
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
    def __ne__(self, other: CellState) -> bool:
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
class FloorMap:
    """
    Floor map from camera frames (the map-update stage); it grows as needed
    """
    def __init__(self, area: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], camera: harmonav._core.vision.CameraModel, params: FloorMapParams = ...) -> None:
        """
        area: (x_min, y_min, x_max, y_max) [m] the map covers at first; camera: the model the frames come
        through; params: resolution, range and the evidence of each frame (FloorMapParams).
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def block(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        """
        Marks the floor `point` (x, y) [m] as an obstacle for planning and the guard (not evidence).
        """
    def clearance(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        """
        The distance [m] from the floor `point` (x, y) to the nearest mapped obstacle foot.
        """
    def ensure(self, area: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> bool:
        """
        Grows the map to cover `area` (min x, min y, max x, max y) [m].
        """
    def integrate(self, binary: numpy.ndarray, pose: harmonav._core.sim.Pose) -> None:
        """
        Adds a binary image (the pipeline's, the camera's size) seen from the robot's `pose`.
        """
    def known(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> bool:
        """
        Whether the floor `point` (x, y) [m] has been seen.
        """
    def mark_footprint(self, pose: harmonav._core.sim.Pose, radius: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Marks the floor under a footprint of `radius` [m] at `pose` as traversed (free).
        """
    def obstacle_points(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        the obstacle feet of the occupied cells (n x 2) [m]
        """
    def occupied(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> bool:
        """
        Whether the floor point (x, y) [m] is mapped occupied.
        """
    def state(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> CellState:
        """
        The CellState of the floor `point` (x, y) [m].
        """
    @property
    def blind_radius(self) -> float:
        """
        [m]
        """
    @property
    def log_odds(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float32], "[m, n]"]:
        ...
    @property
    def origin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def rays(self) -> int:
        """
        ground rays across the field of view
        """
    @property
    def resolution(self) -> float:
        ...
    @property
    def seen(self) -> numpy.typing.NDArray[numpy.uint8]:
        ...
    @property
    def shape(self) -> tuple[int, int]:
        ...
    @property
    def traversed(self) -> numpy.typing.NDArray[numpy.uint8]:
        ...
class GridPlannerParams:
    """
    A* on the floor map: the costs of a path
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['unknown_cost', 'clearance_cost', 'preferred_clearance', 'partial_progress']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, unknown_cost: float = 0.5, clearance_cost: float = 2.0, preferred_clearance: float = 0.5, partial_progress: float = 0.3) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            unknown_cost: extra cost per metre through cells never seen
            clearance_cost: see the attribute
            preferred_clearance: [m]
            partial_progress: [m]
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def clearance_cost(self) -> float:
        ...
    @clearance_cost.setter
    def clearance_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def partial_progress(self) -> float:
        """
        [m]
        """
    @partial_progress.setter
    def partial_progress(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def preferred_clearance(self) -> float:
        """
        [m]
        """
    @preferred_clearance.setter
    def preferred_clearance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def unknown_cost(self) -> float:
        """
        extra cost per metre through cells never seen
        """
    @unknown_cost.setter
    def unknown_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GridPlanner:
    """
    A* on a floor map (8-connected, inflated obstacles)
    """
    def __init__(self, params: GridPlannerParams = ...) -> None:
        """
        params: the costs of a path (GridPlannerParams).
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def plan(self, map: FloorMap, start: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], inflation: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        The path (n x 2) [m] from start to goal on the FloorMap `map`, kept `inflation` [m] off
        obstacles; empty without one.
        """
    @property
    def params(self) -> GridPlannerParams:
        ...
class PlannerKind:
    """
    Members:
    
      image
    
      floor_map
    """
    __members__: typing.ClassVar[dict[str, PlannerKind]]
    floor_map: typing.ClassVar[PlannerKind]
    image: typing.ClassVar[PlannerKind]
    @typing.overload
    def __eq__(self, other: PlannerKind) -> bool:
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
    def __ne__(self, other: PlannerKind) -> bool:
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
class FloorModel:
    """
    what reads a frame as free floor
    
    Members:
    
      algorithm2 : the paper's Algorithm 2
    
      appearance : the floor appearance model learned in front of the robot
    
      both : free only where both read floor
    
      auto : both, or the appearance model alone where Algorithm 2 splits the floor in front at the start
    """
    __members__: typing.ClassVar[dict[str, FloorModel]]
    algorithm2: typing.ClassVar[FloorModel]
    appearance: typing.ClassVar[FloorModel]
    auto: typing.ClassVar[FloorModel]
    both: typing.ClassVar[FloorModel]
    @typing.overload
    def __eq__(self, other: FloorModel) -> bool:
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
    def __ne__(self, other: FloorModel) -> bool:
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
class Feedback:
    """
    Members:
    
      odometry
    
      true_pose
    """
    __members__: typing.ClassVar[dict[str, Feedback]]
    odometry: typing.ClassVar[Feedback]
    true_pose: typing.ClassVar[Feedback]
    @typing.overload
    def __eq__(self, other: Feedback) -> bool:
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
    def __ne__(self, other: Feedback) -> bool:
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
class TurnMode:
    """
    how long a turn of Algorithm 3 lasts within a sampling step
    
    Members:
    
      settle : turn until the heading is reached, then straight for the rest of the step
    
      held : the wheel speeds held for the whole step (Algorithm 3 read literally)
    """
    __members__: typing.ClassVar[dict[str, TurnMode]]
    held: typing.ClassVar[TurnMode]
    settle: typing.ClassVar[TurnMode]
    @typing.overload
    def __eq__(self, other: TurnMode) -> bool:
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
    def __ne__(self, other: TurnMode) -> bool:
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
class Outcome:
    """
    Members:
    
      reached_goal
    
      collision
    
      no_path
    
      timeout
    
      error
    
      stopped
    """
    __members__: typing.ClassVar[dict[str, Outcome]]
    collision: typing.ClassVar[Outcome]
    error: typing.ClassVar[Outcome]
    no_path: typing.ClassVar[Outcome]
    reached_goal: typing.ClassVar[Outcome]
    stopped: typing.ClassVar[Outcome]
    timeout: typing.ClassVar[Outcome]
    @typing.overload
    def __eq__(self, other: Outcome) -> bool:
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
    def __ne__(self, other: Outcome) -> bool:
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
class NavParams:
    """
    The navigation loop as a whole: clock, speed, end, footprint
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['dt', 'substeps', 'odometry_interval', 'pulse_interpolation', 'speed', 'auto_speed', 'min_auto_speed', 'time_limit', 'stall_time', 'stall_progress', 'robot_radius', 'feedback', 'score_speed', 'keep_map', 'livelock_looks', 'livelock_distance', 'lift_livelock_marks']
    feedback: Feedback
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, dt: float = 0.1, substeps: int = 4, odometry_interval: float = 0.1, pulse_interpolation: bool = True, speed: float = 0.4, auto_speed: bool = True, min_auto_speed: float = 0.1, time_limit: float = 120.0, stall_time: float = 0.0, stall_progress: float = 0.25, robot_radius: float = 0.2, feedback: Feedback = ..., score_speed: float = 0.0, keep_map: bool = False, livelock_looks: int = 12, livelock_distance: float = 0.15, lift_livelock_marks: bool = True) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            dt: control sampling time [s]
            substeps: simulator: RK4 steps per sampling step
            odometry_interval: the wheels held in pieces of at most this, the odometry updated after each [s]
            pulse_interpolation: between encoder pulses, the commanded travel kept within the counted pulse interval
            speed: v_ref along the planned path [m/s]
            auto_speed: slow v_ref to the controllers' r_m' range
            min_auto_speed: [m/s]
            time_limit: [s]
            stall_time: no progress of stall_progress toward the goal for this long ends the run as a timeout [s]; 0: off
            stall_progress: [m]
            robot_radius: [m]
            feedback: see the attribute
            score_speed: [m/s]
            keep_map: return the floor map at the end of the run (NavResult.map)
            livelock_looks: this many looks in a row from one place block the way tried; the third time: safe stop (0: off)
            livelock_distance: [m]
            lift_livelock_marks: unblock the cells livelocks blocked once they wall the goal off, and plan again
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def auto_speed(self) -> bool:
        """
        slow v_ref to the controllers' r_m' range
        """
    @auto_speed.setter
    def auto_speed(self, arg0: bool) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        control sampling time [s]
        """
    @dt.setter
    def dt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def keep_map(self) -> bool:
        """
        return the floor map at the end of the run (NavResult.map)
        """
    @keep_map.setter
    def keep_map(self, arg0: bool) -> None:
        ...
    @property
    def lift_livelock_marks(self) -> bool:
        """
        unblock the cells livelocks blocked once they wall the goal off, and plan again
        """
    @lift_livelock_marks.setter
    def lift_livelock_marks(self, arg0: bool) -> None:
        ...
    @property
    def livelock_distance(self) -> float:
        """
        [m]
        """
    @livelock_distance.setter
    def livelock_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def livelock_looks(self) -> int:
        """
        this many looks in a row from one place block the way tried; the third time: safe stop (0: off)
        """
    @livelock_looks.setter
    def livelock_looks(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_auto_speed(self) -> float:
        """
        [m/s]
        """
    @min_auto_speed.setter
    def min_auto_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odometry_interval(self) -> float:
        """
        the wheels held in pieces of at most this, the odometry updated after each [s]
        """
    @odometry_interval.setter
    def odometry_interval(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pulse_interpolation(self) -> bool:
        """
        between encoder pulses, the commanded travel kept within the counted pulse interval
        """
    @pulse_interpolation.setter
    def pulse_interpolation(self, arg0: bool) -> None:
        ...
    @property
    def robot_radius(self) -> float:
        """
        [m]
        """
    @robot_radius.setter
    def robot_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def score_speed(self) -> float:
        """
        [m/s]
        """
    @score_speed.setter
    def score_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        v_ref along the planned path [m/s]
        """
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stall_progress(self) -> float:
        """
        [m]
        """
    @stall_progress.setter
    def stall_progress(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stall_time(self) -> float:
        """
        no progress of stall_progress toward the goal for this long ends the run as a timeout [s]; 0: off
        """
    @stall_time.setter
    def stall_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def substeps(self) -> int:
        """
        simulator: RK4 steps per sampling step
        """
    @substeps.setter
    def substeps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def time_limit(self) -> float:
        """
        [s]
        """
    @time_limit.setter
    def time_limit(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LookParams:
    """
    The look stage: stand, take a frame, read the floor
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['floor_model', 'appearance', 'patterned_below', 'look_time', 'spin_speed', 'record_frames_every', 'learn_seen_floor']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, floor_model: FloorModel = ..., appearance: harmonav._core.vision.FloorAppearanceParams = ..., patterned_below: float = 0.95, look_time: float = 0.0, spin_speed: float = 0.25, record_frames_every: int = 0, learn_seen_floor: bool = True) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            floor_model: auto (default), algorithm2 (the paper's), appearance or both
            appearance: the floor appearance model
            patterned_below: auto: patterned when Algorithm 2 reads less (and more than 1 minus it) of the clear floor in front as floor
            look_time: time spent standing per look [s]
            spin_speed: wheel speed of turns in place to look [m/s]
            record_frames_every: keep the images of every n-th look (0: none)
            learn_seen_floor: after the start, the appearance model learns only reference pixels whose floor the map holds seen free (no obstacle cell next to it); off: every reference pixel that reads as floor
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def appearance(self) -> harmonav._core.vision.FloorAppearanceParams:
        """
        the floor appearance model
        """
    @appearance.setter
    def appearance(self, arg0: harmonav._core.vision.FloorAppearanceParams) -> None:
        ...
    @property
    def floor_model(self) -> FloorModel:
        """
        auto (default), algorithm2 (the paper's), appearance or both
        """
    @floor_model.setter
    def floor_model(self, arg0: FloorModel) -> None:
        ...
    @property
    def learn_seen_floor(self) -> bool:
        """
        after the start, the appearance model learns only reference pixels whose floor the map holds seen free (no obstacle cell next to it); off: every reference pixel that reads as floor
        """
    @learn_seen_floor.setter
    def learn_seen_floor(self, arg0: bool) -> None:
        ...
    @property
    def look_time(self) -> float:
        """
        time spent standing per look [s]
        """
    @look_time.setter
    def look_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def patterned_below(self) -> float:
        """
        auto: patterned when Algorithm 2 reads less (and more than 1 minus it) of the clear floor in front as floor
        """
    @patterned_below.setter
    def patterned_below(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def record_frames_every(self) -> int:
        """
        keep the images of every n-th look (0: none)
        """
    @record_frames_every.setter
    def record_frames_every(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def spin_speed(self) -> float:
        """
        wheel speed of turns in place to look [m/s]
        """
    @spin_speed.setter
    def spin_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PlanParams:
    """
    The plan stage: a path, a turn to look first, or no path
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['kind', 'horizon', 'inflation_margin', 'look_turn', 'scan_turn', 'no_path_timeout', 'look_around', 'grid', 'image']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, kind: PlannerKind = ..., horizon: float = 2.5, inflation_margin: float = 0.08, look_turn: float = 0.6, scan_turn: float = 0.7, no_path_timeout: float = 20.0, look_around: bool = True, grid: GridPlannerParams = ..., image: harmonav._core.vision.PlannerParams = ...) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            kind: floor_map (default) or image (the paper's)
            horizon: [m]
            inflation_margin: [m]
            look_turn: [rad]
            scan_turn: [rad]
            no_path_timeout: [s]
            look_around: turn once around on the spot at the start, looking
            grid: floor_map: the A* costs
            image: image: the image-plane planner (half_width: the robot radius)
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def grid(self) -> GridPlannerParams:
        """
        floor_map: the A* costs
        """
    @grid.setter
    def grid(self, arg0: GridPlannerParams) -> None:
        ...
    @property
    def horizon(self) -> float:
        """
        [m]
        """
    @horizon.setter
    def horizon(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def image(self) -> harmonav._core.vision.PlannerParams:
        """
        image: the image-plane planner (half_width: the robot radius)
        """
    @image.setter
    def image(self, arg0: harmonav._core.vision.PlannerParams) -> None:
        ...
    @property
    def inflation_margin(self) -> float:
        """
        [m]
        """
    @inflation_margin.setter
    def inflation_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kind(self) -> PlannerKind:
        """
        floor_map (default) or image (the paper's)
        """
    @kind.setter
    def kind(self, arg0: PlannerKind) -> None:
        ...
    @property
    def look_around(self) -> bool:
        """
        turn once around on the spot at the start, looking
        """
    @look_around.setter
    def look_around(self, arg0: bool) -> None:
        ...
    @property
    def look_turn(self) -> float:
        """
        [rad]
        """
    @look_turn.setter
    def look_turn(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def no_path_timeout(self) -> float:
        """
        [s]
        """
    @no_path_timeout.setter
    def no_path_timeout(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def scan_turn(self) -> float:
        """
        [rad]
        """
    @scan_turn.setter
    def scan_turn(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GuardParams:
    """
    The guard stage: each commanded step checked against the map
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['enabled', 'margin', 'min_margin', 'unknown', 'fallback', 'back_off']
    enabled: bool
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, enabled: bool = True, margin: float = 0.05, min_margin: float = 0.01, unknown: bool = True, fallback: bool = True, back_off: float = 0.06) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            enabled: see the attribute
            margin: kept beyond the robot radius [m]
            min_margin: the least margin, in a passage that needs less [m]
            unknown: refuse steps onto floor never seen
            fallback: replace a refused step by the plain path-following step when that one is allowed
            back_off: how far a robot within the margin backs away when its first step is refused [m]; 0: off
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def back_off(self) -> float:
        """
        how far a robot within the margin backs away when its first step is refused [m]; 0: off
        """
    @back_off.setter
    def back_off(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fallback(self) -> bool:
        """
        replace a refused step by the plain path-following step when that one is allowed
        """
    @fallback.setter
    def fallback(self, arg0: bool) -> None:
        ...
    @property
    def margin(self) -> float:
        """
        kept beyond the robot radius [m]
        """
    @margin.setter
    def margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_margin(self) -> float:
        """
        the least margin, in a passage that needs less [m]
        """
    @min_margin.setter
    def min_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def unknown(self) -> bool:
        """
        refuse steps onto floor never seen
        """
    @unknown.setter
    def unknown(self, arg0: bool) -> None:
        ...
class MoverParams:
    """
    Moving obstacles: estimated between looks from the map against the view, given way to
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['enabled', 'cluster', 'min_points', 'free_evidence', 'still_gap', 'min_speed', 'max_speed', 'growth', 'forget', 'look_interval', 'linger', 'max_look_gap', 'margin', 'horizon', 'max_give_way', 'paths', 'fitted_forget', 'fitted_growth', 'follow', 'follow_baseline']
    enabled: bool
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, enabled: bool = True, cluster: float = 0.15, min_points: int = 3, free_evidence: float = 0.75, still_gap: float = 0.1, min_speed: float = 0.04, max_speed: float = 0.5, growth: float = 0.1, forget: float = 6.0, look_interval: float = 0.6, linger: float = 30.0, max_look_gap: float = 0.0, margin: float = 0.1, horizon: float = 5.0, max_give_way: float = 20.0, paths: bool = False, fitted_forget: float = 15.0, fitted_growth: float = 0.05, follow: bool = False, follow_baseline: float = 0.6) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            enabled: see the attribute
            cluster: feet nearer than this are one obstacle [m]
            min_points: feet on floor seen free before that make an obstacle moved
            free_evidence: log-odds at or below minus this: floor seen free
            still_gap: a foot this near an obstacle the map held is that one [m]
            min_speed: slower tracks are still obstacles [m/s]
            max_speed: the fastest a mover is taken to go [m/s]
            growth: a track's predicted place widens by this per second [m/s]
            forget: a track not seen for this long is dropped [s]
            look_interval: while motion was seen within linger, at most this long between looks [s]
            linger: [s]
            max_look_gap: with the watch on, at most this long tracked between two looks, motion seen or not [s]; 0: off
            margin: kept from a mover's predicted feet beyond the robot radius [m]
            horizon: the path and the robot's place checked this far ahead [s]
            max_give_way: giving way this long without getting 0.25 m nearer the goal ends the run as a safe stop [s]
            paths: a track's path fitted to its sightings: a circle, else a line turned back at the walls; off: constant speed and turn rate
            fitted_forget: a track on a fitted path is kept this long unseen [s]
            fitted_growth: a track on a fitted path: its predicted place widens by this per second [m/s]
            follow: a track not found among what moved in is followed through the look's compact obstacle nearest where it was (its velocity once two in a row are fast enough), and an obstacle a look from the same spot saw elsewhere is a moving track: movers too slow to move in are found
            follow_baseline: a followed track's velocity from its sightings over this long at least; births against a look this long before at least [s]
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def cluster(self) -> float:
        """
        feet nearer than this are one obstacle [m]
        """
    @cluster.setter
    def cluster(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fitted_forget(self) -> float:
        """
        a track on a fitted path is kept this long unseen [s]
        """
    @fitted_forget.setter
    def fitted_forget(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fitted_growth(self) -> float:
        """
        a track on a fitted path: its predicted place widens by this per second [m/s]
        """
    @fitted_growth.setter
    def fitted_growth(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def follow(self) -> bool:
        """
        a track not found among what moved in is followed through the look's compact obstacle nearest where it was (its velocity once two in a row are fast enough), and an obstacle a look from the same spot saw elsewhere is a moving track: movers too slow to move in are found
        """
    @follow.setter
    def follow(self, arg0: bool) -> None:
        ...
    @property
    def follow_baseline(self) -> float:
        """
        a followed track's velocity from its sightings over this long at least; births against a look this long before at least [s]
        """
    @follow_baseline.setter
    def follow_baseline(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def forget(self) -> float:
        """
        a track not seen for this long is dropped [s]
        """
    @forget.setter
    def forget(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def free_evidence(self) -> float:
        """
        log-odds at or below minus this: floor seen free
        """
    @free_evidence.setter
    def free_evidence(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def growth(self) -> float:
        """
        a track's predicted place widens by this per second [m/s]
        """
    @growth.setter
    def growth(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def horizon(self) -> float:
        """
        the path and the robot's place checked this far ahead [s]
        """
    @horizon.setter
    def horizon(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def linger(self) -> float:
        """
        [s]
        """
    @linger.setter
    def linger(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def look_interval(self) -> float:
        """
        while motion was seen within linger, at most this long between looks [s]
        """
    @look_interval.setter
    def look_interval(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def margin(self) -> float:
        """
        kept from a mover's predicted feet beyond the robot radius [m]
        """
    @margin.setter
    def margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_give_way(self) -> float:
        """
        giving way this long without getting 0.25 m nearer the goal ends the run as a safe stop [s]
        """
    @max_give_way.setter
    def max_give_way(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_look_gap(self) -> float:
        """
        with the watch on, at most this long tracked between two looks, motion seen or not [s]; 0: off
        """
    @max_look_gap.setter
    def max_look_gap(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_speed(self) -> float:
        """
        the fastest a mover is taken to go [m/s]
        """
    @max_speed.setter
    def max_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_points(self) -> int:
        """
        feet on floor seen free before that make an obstacle moved
        """
    @min_points.setter
    def min_points(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_speed(self) -> float:
        """
        slower tracks are still obstacles [m/s]
        """
    @min_speed.setter
    def min_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def paths(self) -> bool:
        """
        a track's path fitted to its sightings: a circle, else a line turned back at the walls; off: constant speed and turn rate
        """
    @paths.setter
    def paths(self, arg0: bool) -> None:
        ...
    @property
    def still_gap(self) -> float:
        """
        a foot this near an obstacle the map held is that one [m]
        """
    @still_gap.setter
    def still_gap(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TrackParams:
    """
    The track stage: reference signals, controllers, Algorithm 3
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['fraction', 'max_tracking_error', 'corridor', 'turns', 'first_step_rate', 'interpolation', 'look_before_narrow']
    interpolation: harmonav._core.sim.Interpolation
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, fraction: float = 0.25, max_tracking_error: float = 0.2, corridor: float = 0.1, turns: TurnMode = ..., first_step_rate: bool = False, interpolation: harmonav._core.sim.Interpolation = ..., look_before_narrow: float = 0.4) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            fraction: of each planned path tracked before looking again
            max_tracking_error: [m]; 0: off
            corridor: [m]; 0: off
            turns: settle (default) or held: see TurnMode
            first_step_rate: the first step of a look sees the rate r_m' of the path's first segment (false: 0)
            interpolation: see the attribute
            look_before_narrow: a narrow passage ahead farther than twice this: the tracked part ends this far before it, to look from near first [m]; 0: off
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def corridor(self) -> float:
        """
        [m]; 0: off
        """
    @corridor.setter
    def corridor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def first_step_rate(self) -> bool:
        """
        the first step of a look sees the rate r_m' of the path's first segment (false: 0)
        """
    @first_step_rate.setter
    def first_step_rate(self, arg0: bool) -> None:
        ...
    @property
    def fraction(self) -> float:
        """
        of each planned path tracked before looking again
        """
    @fraction.setter
    def fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def look_before_narrow(self) -> float:
        """
        a narrow passage ahead farther than twice this: the tracked part ends this far before it, to look from near first [m]; 0: off
        """
    @look_before_narrow.setter
    def look_before_narrow(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_tracking_error(self) -> float:
        """
        [m]; 0: off
        """
    @max_tracking_error.setter
    def max_tracking_error(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turns(self) -> TurnMode:
        """
        settle (default) or held: see TurnMode
        """
    @turns.setter
    def turns(self, arg0: TurnMode) -> None:
        ...
class NavConfig:
    """
    Everything that configures a navigation, stage by stage
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['loop', 'look', 'pipeline', 'map', 'plan', 'guard', 'movers', 'track', 'render', 'wheels', 'servo', 'odometry', 'encoders']
    encoders: harmonav._core.robot.EncoderParams
    guard: GuardParams
    look: LookParams
    loop: NavParams
    map: FloorMapParams
    movers: MoverParams
    odometry: harmonav._core.robot.OdometryParams
    pipeline: harmonav._core.vision.PipelineParams
    plan: PlanParams
    render: RenderParams
    track: TrackParams
    wheels: harmonav._core.robot.WheelParams
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, loop: NavParams = ..., look: LookParams = ..., pipeline: harmonav._core.vision.PipelineParams = ..., map: FloorMapParams = ..., plan: PlanParams = ..., guard: GuardParams = ..., movers: MoverParams = ..., track: TrackParams = ..., render: RenderParams = ..., wheels: harmonav._core.robot.WheelParams = ..., servo: harmonav._core.robot.ServoCalibration = ..., odometry: harmonav._core.robot.OdometryParams = ..., encoders: harmonav._core.robot.EncoderParams = ...) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            loop: see the attribute
            look: see the attribute
            pipeline: see the attribute
            map: see the attribute
            plan: see the attribute
            guard: see the attribute
            movers: see the attribute
            track: see the attribute
            render: see the attribute
            wheels: see the attribute
            servo: the wheels' servos (the simulated wheels turn as they do)
            odometry: see the attribute
            encoders: see the attribute
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def servo(self) -> harmonav._core.robot.ServoCalibration:
        """
        the wheels' servos (the simulated wheels turn as they do)
        """
    @servo.setter
    def servo(self, arg0: harmonav._core.robot.ServoCalibration) -> None:
        ...
class LookRecord:
    """
    One look: frame, plan, action
    """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    @property
    def action(self) -> str:
        ...
    @property
    def binary(self) -> typing.Any:
        ...
    @property
    def estimate(self) -> harmonav._core.sim.Pose:
        ...
    @property
    def frame(self) -> typing.Any:
        ...
    @property
    def path(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def pixels(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def pose(self) -> harmonav._core.sim.Pose:
        ...
    @property
    def status(self) -> harmonav._core.vision.PlanStatus:
        ...
    @property
    def t(self) -> float:
        ...
    @property
    def tracked_length(self) -> float:
        ...
class MapSnapshot:
    """
    The floor map at the end of a run
    """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def empty(self) -> bool:
        ...
    @property
    def log_odds(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float32], "[m, n]"]:
        ...
    @property
    def origin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        world point of cell (0, 0)'s corner [m]
        """
    @property
    def resolution(self) -> float:
        """
        [m]
        """
    @property
    def seen(self) -> numpy.typing.NDArray[numpy.uint8]:
        ...
    @property
    def traversed(self) -> numpy.typing.NDArray[numpy.uint8]:
        ...
class NavResult:
    """
    Metrics and logs of one navigation
    """
    def __repr__(self) -> str:
        ...
    @property
    def collided_with(self) -> int:
        ...
    @property
    def collision_in_view(self) -> bool:
        """
        it was in view at the last look
        """
    @property
    def collision_moving(self) -> bool:
        """
        the obstacle hit moves
        """
    @property
    def collision_point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        where the footprint touched it [m]
        """
    @property
    def collision_robot_speed(self) -> float:
        """
        the robot's speed toward it at the contact [m/s]
        """
    @property
    def compute_seconds(self) -> float:
        """
        wall-clock [s]
        """
    @property
    def free_side(self) -> harmonav._core.vision.FreeSide:
        """
        the side the pipeline took as free floor
        """
    @property
    def give_way_time(self) -> float:
        """
        time spent giving way to moving obstacles [s]
        """
    @property
    def guard_fallbacks(self) -> int:
        ...
    @property
    def guard_stops(self) -> int:
        ...
    @property
    def iae(self) -> float:
        """
        axes IAE: sum of (|r_x - x| + |r_y - y|) dt [m s] (eq. 11 per axis, summed)
        """
    @property
    def iae_distance(self) -> float:
        """
        sum of the distance to the step's reference point times dt [m s] (eq. 11 on the distance)
        """
    @property
    def iae_path(self) -> float:
        """
        sum of the distance to the look's planned path times dt [m s] (the paper's navigation IAE)
        """
    @property
    def iae_x(self) -> float:
        ...
    @property
    def iae_y(self) -> float:
        ...
    @property
    def livelocks(self) -> int:
        ...
    @property
    def looks(self) -> int:
        ...
    @property
    def looks_log(self) -> list[LookRecord]:
        ...
    @property
    def map(self) -> MapSnapshot:
        """
        the floor map at the end (with NavParams.keep_map)
        """
    @property
    def message(self) -> str:
        ...
    @property
    def min_clearance(self) -> float:
        """
        [m]
        """
    @property
    def optimal_time(self) -> float:
        """
        [s]
        """
    @property
    def outcome(self) -> Outcome:
        ...
    @property
    def path_length(self) -> float:
        """
        [m]
        """
    @property
    def reference_speed(self) -> float:
        """
        v_ref used [m/s]
        """
    @property
    def score(self) -> float:
        ...
    @property
    def steps(self) -> dict[str, numpy.typing.NDArray[numpy.float64]]:
        """
        Every sampling step, as a dict of numpy columns (t, look, x, y, phi, x_est, y_est, phi_est,
        r_x, r_y, u_x, u_y, speed, heading_error, v_left, v_right, action, dp_left, dp_right,
        clearance, tracking), built once and read-only; action holds robot.WheelAction values
        """
    @property
    def success(self) -> bool:
        ...
    @property
    def time(self) -> float:
        """
        [s]
        """
    @property
    def tracking_aborts(self) -> int:
        ...
    @property
    def turn_time(self) -> float:
        """
        time spent turning on the spot [s]
        """
class Navigator:
    """
    The see-plan-track loop in a simulated world. run() releases the GIL and is safe from many
    threads at once: every run has its own simulated robot, renderer, pipeline and controllers'
    state, so runs in threads go in parallel and each gets what a sequential run gets.
    Ctrl-C stops a run within a step (KeyboardInterrupt); the Navigator stays usable.
    """
    def __init__(self, world: World, controllers: harmonav._core.control.ControllerPair, camera: harmonav._core.vision.CameraModel, config: NavConfig = ...) -> None:
        """
        A navigation of `world` (sect. 4.2-4.5), ready to run.
        
        Args:
            world: obstacles, start pose and goal (nav.example_world, nav.load_world, a BARN scene).
            controllers: the x- and y-direction controllers (a ControllerPair, copied).
            camera: the camera model seeing the floor (nav.default_camera(), vision.load_camera).
            config: every stage's parameters; nav.default_config(controllers=pair) takes dt and v_ref
                from the pair's metadata.
        
        Raises:
            ConfigError: a bad configuration, or a start inside an obstacle.
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def run(self) -> NavResult:
        """
        Runs one navigation until the goal, a collision, no path or the time limit.
        
        Returns:
            NavResult: the outcome, metrics (IAE, path length, clearance, BARN score), the step log
            (steps) and each look (looks_log).
        
        Releases the GIL: runs in threads go in parallel. Ctrl-C stops it (KeyboardInterrupt).
        """
    @property
    def config(self) -> NavConfig:
        ...
    @property
    def world(self) -> World:
        ...
class RobotSetup:
    """
    A robot as it is built (robot file, format harmonav.robot)
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['name', 'servo', 'link', 'wheel_base', 'wheel_radius', 'pulses_per_turn', 'robot_radius', 'reference_speed', 'command_timeout_ms', 'settle_time', 'flush_frames']
    link: harmonav._core.robot.SerialLinkParams
    name: str
    servo: harmonav._core.robot.ServoCalibration
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, name: str = 'paper', servo: harmonav._core.robot.ServoCalibration = ..., link: harmonav._core.robot.SerialLinkParams = ..., wheel_base: float = 0.3, wheel_radius: float = 0.035, pulses_per_turn: int = 4, robot_radius: float = 0.2, reference_speed: float = 0.15, command_timeout_ms: int = 500, settle_time: float = 0.2, flush_frames: int = 2) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            name: see the attribute
            servo: see the attribute
            link: see the attribute
            wheel_base: [m]
            wheel_radius: [m]
            pulses_per_turn: encoder pulses per wheel turn
            robot_radius: footprint radius [m]
            reference_speed: v_ref of the loop for this robot [m/s]
            command_timeout_ms: [ms]
            settle_time: [s]
            flush_frames: see the attribute
        """
    def __repr__(self) -> str:
        ...
    def apply(self, config: NavConfig) -> None:
        """
        Fills the wheel, servo, odometry and footprint parts and v_ref of the NavConfig `config`.
        """
    def differences(self, other: RobotSetup) -> list[str]:
        """
        the fields in which two robots differ, as 'field: this vs other'
        """
    def replace(self, **kwargs) -> typing.Any:
        """
        A copy with the given fields changed.
        """
    def to_json(self, indent: typing.SupportsInt | typing.SupportsIndex = 2) -> str:
        """
        The robot file's text; indent: spaces (-1: one line).
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming a bad field.
        """
    @property
    def command_timeout_ms(self) -> int:
        """
        [ms]
        """
    @command_timeout_ms.setter
    def command_timeout_ms(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def flush_frames(self) -> int:
        ...
    @flush_frames.setter
    def flush_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def pulses_per_turn(self) -> int:
        """
        encoder pulses per wheel turn
        """
    @pulses_per_turn.setter
    def pulses_per_turn(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reference_speed(self) -> float:
        """
        v_ref of the loop for this robot [m/s]
        """
    @reference_speed.setter
    def reference_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_radius(self) -> float:
        """
        footprint radius [m]
        """
    @robot_radius.setter
    def robot_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def settle_time(self) -> float:
        """
        [s]
        """
    @settle_time.setter
    def settle_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_base(self) -> float:
        """
        [m]
        """
    @wheel_base.setter
    def wheel_base(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_radius(self) -> float:
        """
        [m]
        """
    @wheel_radius.setter
    def wheel_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PairSettings:
    """
    What a controller pair was designed for (from its metadata; None where it does not say)
    """
    def __init__(self, *, sampling_time: typing.SupportsFloat | typing.SupportsIndex | None = None, reference_speed: typing.SupportsFloat | typing.SupportsIndex | None = None, first_step_rate: bool | None = None, robot: RobotSetup | None = None) -> None:
        """
        Args:
            sampling_time: Delta t of the design [s].
            reference_speed: the speed of the training references [m/s].
            first_step_rate: whether the training references had their rate at each path's first step.
            robot: the RobotSetup the pair was designed for.
        """
    def __repr__(self) -> str:
        ...
    def empty(self) -> bool:
        ...
    @property
    def first_step_rate(self) -> bool | None:
        """
        whether the training references had their rate at the first step of each path
        """
    @first_step_rate.setter
    def first_step_rate(self, arg0: bool | None) -> None:
        ...
    @property
    def reference_speed(self) -> float | None:
        """
        speed of the training references [m/s]
        """
    @reference_speed.setter
    def reference_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def robot(self) -> RobotSetup | None:
        """
        the robot the pair was designed for
        """
    @robot.setter
    def robot(self, arg0: RobotSetup | None) -> None:
        ...
    @property
    def sampling_time(self) -> float | None:
        """
        Delta t of the design [s]
        """
    @sampling_time.setter
    def sampling_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
class DriveResult:
    """
    How one drive of a Platform went
    """
    def __repr__(self) -> str:
        ...
    @property
    def dp_left(self) -> float:
        """
        encoder increments over the drive [pulses]
        """
    @property
    def dp_right(self) -> float:
        """
        [pulses]
        """
    @property
    def message(self) -> str:
        ...
    @property
    def ok(self) -> bool:
        """
        False: the run ends, for `outcome` and `message`
        """
    @property
    def outcome(self) -> Outcome:
        ...
class SimulatedPlatform:
    """
    The simulated robot the Navigator drives, to step call by call: the world, the rendered
    camera, the unicycle of eq. 1 with the wheels held over each drive, collisions of the
    footprint, encoders. The same code as Navigator.run's platform.
    
    Safe to share between threads: the calls release the GIL and are serialised.
    """
    def __init__(self, world: World, camera: harmonav._core.vision.CameraModel, config: NavConfig = ...) -> None:
        """
        The robot at the world's start, time 0.
        
        Args:
            world: the world (copied).
            camera: the camera model the frames are rendered with.
            config: uses render, odometry, encoders, wheels.wheel_base, loop.robot_radius and
                loop.substeps.
        
        Raises:
            ConfigError: a bad configuration or world.
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def capture(self) -> tuple:
        """
        Takes a frame where the robot stands now.
        
        Returns:
            (frame, outcome, message): the BGR frame (H x W x 3 uint8), or None with the
            outcome and message that end the run (a non-finite pose).
        """
    def drive(self, wheels: harmonav._core.robot.WheelSpeeds, duration: typing.SupportsFloat | typing.SupportsIndex) -> DriveResult:
        """
        Holds `wheels`, the wheel speeds (robot.WheelSpeeds, [m/s]), for `duration` [s] (eq. 1, loop.substeps
        RK4 steps, the footprint checked after each).
        
        Returns:
            DriveResult: ok False on a collision (outcome collision), the encoder increments.
        
        Raises:
            ConfigError: a negative or non-finite duration, non-finite wheel speeds.
        """
    def wait(self, seconds: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Lets `seconds` pass standing still.
        """
    @property
    def clearance(self) -> float:
        """
        footprint clearance at the end of the last drive (at the start: there) [m]
        """
    @property
    def collided_with(self) -> int:
        """
        the obstacle hit (-1: none)
        """
    @property
    def min_clearance(self) -> float:
        """
        smallest footprint clearance so far [m]
        """
    @property
    def path_length(self) -> float:
        """
        travelled [m]
        """
    @property
    def pose(self) -> harmonav._core.sim.Pose:
        """
        the true pose
        """
    @property
    def time(self) -> float:
        """
        time since the start [s]
        """
    @property
    def world(self) -> World:
        ...
class PlatformCall:
    """
    A call of the navigation loop on its platform
    """
    class Kind:
        """
        Members:
        
          capture
        
          drive
        
          wait
        
          finished
        """
        __members__: typing.ClassVar[dict[str, PlatformCall.Kind]]
        capture: typing.ClassVar[PlatformCall.Kind]
        drive: typing.ClassVar[PlatformCall.Kind]
        finished: typing.ClassVar[PlatformCall.Kind]
        wait: typing.ClassVar[PlatformCall.Kind]
        @typing.overload
        def __eq__(self, other: PlatformCall.Kind) -> bool:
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
        def __ne__(self, other: PlatformCall.Kind) -> bool:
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
    def __repr__(self) -> str:
        ...
    @property
    def duration(self) -> float:
        """
        drive, wait [s]
        """
    @property
    def kind(self) -> PlatformCall.Kind:
        ...
    @property
    def wheels(self) -> harmonav._core.robot.WheelSpeeds:
        """
        drive: the wheel speeds [m/s]
        """
class CallAnswer:
    """
    What came of a platform call, and the platform's state after it
    """
    def __init__(self, *, ok: bool = True, outcome: Outcome = Outcome.error, message: str = '', frame: numpy.ndarray | None = None, dp_left: typing.SupportsFloat | typing.SupportsIndex = 0.0, dp_right: typing.SupportsFloat | typing.SupportsIndex = 0.0, clearance: typing.SupportsFloat | typing.SupportsIndex = 0.0, time: typing.SupportsFloat | typing.SupportsIndex = 0.0, pose: harmonav._core.sim.Pose | None = None, path_length: typing.SupportsFloat | typing.SupportsIndex = 0.0, min_clearance: typing.SupportsFloat | typing.SupportsIndex = 0.0, collided_with: typing.SupportsInt | typing.SupportsIndex = -1) -> None:
        """
        ok, outcome, message: capture and drive (ok False ends the run); frame: capture (BGR uint8,
        copied); dp_left, dp_right [pulses], clearance [m]: drive; time [s], pose (true; None where
        unknown), path_length [m], min_clearance [m], collided_with: the platform after the call.
        """
    def __repr__(self) -> str:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def ok(self) -> bool:
        ...
    @property
    def outcome(self) -> Outcome:
        ...
    @property
    def pose(self) -> harmonav._core.sim.Pose | None:
        ...
    @property
    def time(self) -> float:
        ...
class SteppedPilot:
    """
    The navigation loop (the Pilot of Navigator.run, unchanged) on a thread of its own, each of
    its platform calls handed out by next_call() and answered by answer(): drive the loop from
    outside, one call at a time (the Gymnasium policy harmonav.gym.PilotPolicy).
    
    Not for sharing between threads: one owner calls next_call and answer in turn (misuse is
    refused with RuntimeError, never a data race). next_call waits with the GIL released and
    raises KeyboardInterrupt on Ctrl-C; close() (also on garbage collection) ends the run.
    """
    def __init__(self, controllers: harmonav._core.control.ControllerPair, camera: harmonav._core.vision.CameraModel, config: NavConfig, world: World, initial: CallAnswer) -> None:
        """
        Starts a navigation of `world`'s mission (as Navigator.run).
        
        Args:
            controllers: the x- and y-direction controllers (copied).
            camera: the camera model the loop sees the floor with.
            config: every stage's parameters, as for Navigator.
            world: whose start, goal and tolerance make the mission (the platform holds the world).
            initial: the platform's state before the first call (time, true pose, clearances).
        
        Raises:
            ConfigError: a bad configuration or controllers unfit for the robot's axes.
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def answer(self, answer: CallAnswer) -> None:
        """
        Answers the call handed out by next_call with `answer`, the CallAnswer of the platform
        (RuntimeError when there is none).
        """
    def close(self) -> None:
        """
        Ends the run (the call waiting fails with Outcome.stopped) and waits for its thread.
        """
    def next_call(self, timeout: typing.SupportsFloat | typing.SupportsIndex = -1.0) -> PlatformCall:
        """
        The call the loop waits on (Kind.finished once the run has ended); the same call until
        answered. Waits up to `timeout` [s] (< 0: without limit) with the GIL released.
        """
    def result(self) -> NavResult:
        """
        The NavResult once finished (RuntimeError before).
        """
    @property
    def finished(self) -> bool:
        ...
def apply_pair_settings(pair: harmonav._core.control.ControllerPair, config: NavConfig) -> PairSettings:
    """
    sets config.loop.dt, config.loop.speed (and auto_speed off) and config.track.first_step_rate from the pair's metadata; returns what was applied
    """
def barn_score(success: bool, time: typing.SupportsFloat | typing.SupportsIndex, optimal_time: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    The BARN score success * t_opt / clip(t, 2 t_opt, 8 t_opt): success (reached the goal), time [s]
    of the run, optimal_time t_opt [s].
    """
def base_config(robot_width: typing.SupportsFloat | typing.SupportsIndex) -> NavConfig:
    """
    The set-up of harmonav::nav::default_config for a robot robot_width [m] wide (Python: nav.default_config)
    """
def check_passage(world: World, radius: typing.SupportsFloat | typing.SupportsIndex, side_margin: typing.SupportsFloat | typing.SupportsIndex = 0.03, resolution: typing.SupportsFloat | typing.SupportsIndex = 0.02) -> PassageCheck:
    """
    Whether a footprint of `radius` [m] passes from `world`'s start to its goal with `side_margin` [m] a side:
    a grid search (cells of `resolution` [m]) over the footprint's centre, obstacles standing still only.
    Releases the GIL on a copy of the world: searches in threads run in parallel.
    """
def config_for(robot: RobotSetup) -> NavConfig:
    """
    The navigation set-up of harmonav::nav::config_for for a robot (Python: nav.default_config(robot=...))
    """
def load_robot_setup(path: str) -> RobotSetup:
    """
    Reads the robot file (format harmonav.robot) at `path`.
    """
def load_world(path: str) -> World:
    """
    Reads the world file at `path` (harmonav or BARN format).
    """
def pair_settings(pair: harmonav._core.control.ControllerPair) -> PairSettings:
    """
    sampling_time and reference_speed from the pair's metadata (or the x controller's)
    """
def robot_mismatch(settings: PairSettings, config: NavConfig) -> str:
    """
    '' when the pair of these PairSettings `settings` was designed for the robot `config` drives (or
    does not say), else what differs
    """
def robot_of(config: NavConfig) -> RobotSetup:
    """
    The robot the navigation configuration `config` drives.
    """
def robot_setup_from_json(text: str, source: str = '') -> RobotSetup:
    """
    A robot from a robot file's text; `source` names it in errors.
    """
def save_world(world: World, path: str) -> None:
    """
    Writes `world` to the file `path`.
    """
def settings_from_metadata(metadata_json: str) -> PairSettings:
    """
    The PairSettings in a pair's metadata: metadata_json, the JSON object's text.
    """
def world_from_json(text: str, source: str = '') -> World:
    """
    A world from a world file's text (harmonav or BARN format); `source` names it in errors.
    """
def world_mission(world: World) -> dict:
    """
    The mission of a world (start, goal, goal_tolerance, optimal_length) as Navigator.run has it
    """
def world_to_json(world: World, indent: typing.SupportsInt | typing.SupportsIndex = 2) -> str:
    """
    The world file's text of `world`; indent: spaces (-1: one line).
    """
