"""
Algorithm 2, the image-plane planner and camera models (eq. 20-22)
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['CameraModel', 'ContrastMethod', 'FloorAngleCamera', 'FloorAngleParams', 'FloorAppearance', 'FloorAppearanceParams', 'FreeSide', 'ImagePath', 'ImagePlanner', 'PinholeCamera', 'PinholeParams', 'Pipeline', 'PipelineParams', 'PipelineStatus', 'PlanStatus', 'PlannerParams', 'ThresholdMethod', 'adjust_contrast', 'camera_from_json', 'contrast_table', 'gaussian_blur', 'geometric_mean_filter', 'get_num_threads', 'load_camera', 'save_camera', 'segment', 'set_num_threads', 'to_grey']
class ContrastMethod:
    """
    Step 4 of Algorithm 2
    
    Members:
    
      none
    
      linear
    
      equalize
    """
    __members__: typing.ClassVar[dict[str, ContrastMethod]]
    equalize: typing.ClassVar[ContrastMethod]
    linear: typing.ClassVar[ContrastMethod]
    none: typing.ClassVar[ContrastMethod]
    @typing.overload
    def __eq__(self, other: ContrastMethod) -> bool:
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
    def __ne__(self, other: ContrastMethod) -> bool:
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
class ThresholdMethod:
    """
    Step 6 of Algorithm 2
    
    Members:
    
      otsu
    
      fixed
    
      adaptive_mean
    
      adaptive_gaussian
    """
    __members__: typing.ClassVar[dict[str, ThresholdMethod]]
    adaptive_gaussian: typing.ClassVar[ThresholdMethod]
    adaptive_mean: typing.ClassVar[ThresholdMethod]
    fixed: typing.ClassVar[ThresholdMethod]
    otsu: typing.ClassVar[ThresholdMethod]
    @typing.overload
    def __eq__(self, other: ThresholdMethod) -> bool:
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
    def __ne__(self, other: ThresholdMethod) -> bool:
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
class FreeSide:
    """
    Which side of the threshold is free floor
    
    Members:
    
      bright
    
      dark
    
      floor : the side of the floor just in front of the robot (bottom band of the image)
    """
    __members__: typing.ClassVar[dict[str, FreeSide]]
    bright: typing.ClassVar[FreeSide]
    dark: typing.ClassVar[FreeSide]
    floor: typing.ClassVar[FreeSide]
    @typing.overload
    def __eq__(self, other: FreeSide) -> bool:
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
    def __ne__(self, other: FreeSide) -> bool:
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
class PipelineStatus:
    """
    Members:
    
      ok
    
      empty_image
    
      bad_type
    
      bad_channels
    
      failed
    
      too_large
    """
    __members__: typing.ClassVar[dict[str, PipelineStatus]]
    bad_channels: typing.ClassVar[PipelineStatus]
    bad_type: typing.ClassVar[PipelineStatus]
    empty_image: typing.ClassVar[PipelineStatus]
    failed: typing.ClassVar[PipelineStatus]
    ok: typing.ClassVar[PipelineStatus]
    too_large: typing.ClassVar[PipelineStatus]
    @typing.overload
    def __eq__(self, other: PipelineStatus) -> bool:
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
    def __ne__(self, other: PipelineStatus) -> bool:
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
class PipelineParams:
    """
    Settings of Algorithm 2's stages
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['blur_kernel', 'blur_sigma', 'contrast', 'contrast_gain', 'contrast_pivot', 'geometric_mean_kernel', 'threshold', 'fixed_threshold', 'min_class_separation', 'adaptive_block', 'adaptive_offset', 'free_side']
    free_side: FreeSide
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, blur_kernel: int = 5, blur_sigma: float = 0.0, contrast: ContrastMethod = ..., contrast_gain: float = 1.5, contrast_pivot: float = 128.0, geometric_mean_kernel: int = 3, threshold: ThresholdMethod = ..., fixed_threshold: float = 110.0, min_class_separation: float = 40.0, adaptive_block: int = 31, adaptive_offset: float = -5.0, free_side: FreeSide = ...) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            blur_kernel: step 3: odd Gaussian kernel size [px]; 0: none
            blur_sigma: [px]; 0: from the kernel size
            contrast: step 4
            contrast_gain: see the attribute
            contrast_pivot: see the attribute
            geometric_mean_kernel: step 5: odd window [px]; 0/1: none
            threshold: step 6
            fixed_threshold: see the attribute
            min_class_separation: see the attribute
            adaptive_block: see the attribute
            adaptive_offset: see the attribute
            free_side: see the attribute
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
    def adaptive_block(self) -> int:
        ...
    @adaptive_block.setter
    def adaptive_block(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def adaptive_offset(self) -> float:
        ...
    @adaptive_offset.setter
    def adaptive_offset(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def blur_kernel(self) -> int:
        """
        step 3: odd Gaussian kernel size [px]; 0: none
        """
    @blur_kernel.setter
    def blur_kernel(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def blur_sigma(self) -> float:
        """
        [px]; 0: from the kernel size
        """
    @blur_sigma.setter
    def blur_sigma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contrast(self) -> ContrastMethod:
        """
        step 4
        """
    @contrast.setter
    def contrast(self, arg0: ContrastMethod) -> None:
        ...
    @property
    def contrast_gain(self) -> float:
        ...
    @contrast_gain.setter
    def contrast_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contrast_pivot(self) -> float:
        ...
    @contrast_pivot.setter
    def contrast_pivot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fixed_threshold(self) -> float:
        ...
    @fixed_threshold.setter
    def fixed_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def geometric_mean_kernel(self) -> int:
        """
        step 5: odd window [px]; 0/1: none
        """
    @geometric_mean_kernel.setter
    def geometric_mean_kernel(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_class_separation(self) -> float:
        ...
    @min_class_separation.setter
    def min_class_separation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threshold(self) -> ThresholdMethod:
        """
        step 6
        """
    @threshold.setter
    def threshold(self, arg0: ThresholdMethod) -> None:
        ...
class FloorAppearanceParams:
    """
    The floor appearance model: a (brightness, r, g) histogram learned in front
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['brightness_bins', 'chroma_bins', 'blur_kernel', 'min_share', 'region_height', 'region_width', 'update_rate', 'median_kernel', 'edge_threshold', 'edge_gap', 'sharp_rows']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, brightness_bins: int = 24, chroma_bins: int = 48, blur_kernel: int = 5, min_share: float = 0.002, region_height: float = 0.16666666666666666, region_width: float = 0.6, update_rate: float = 0.3, median_kernel: int = 5, edge_threshold: float = 24.0, edge_gap: int = 5, sharp_rows: float = 0.3) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            brightness_bins: bins of (R + G + B) / 3
            chroma_bins: bins of each of r and g (chromaticity)
            blur_kernel: odd Gaussian kernel first [px]; 0: none
            min_share: a pixel is floor when the learned floor's share in its bin and the next ones reaches this
            region_height: reference region: bottom share of the rows
            region_width: reference region: middle share of the columns
            update_rate: weight of a new look's reference pixels
            median_kernel: odd median filter of the binary [px]
            edge_threshold: brightness spread over 3 x 3 above which a pixel is an edge, not learned [grey levels]; 0: off
            edge_gap: an edge pixel is floor within a non-floor run this short with floor at both ends [px]
            sharp_rows: top share of the rows (the far floor) also read by the unblurred colour [-]; 0: off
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
    def blur_kernel(self) -> int:
        """
        odd Gaussian kernel first [px]; 0: none
        """
    @blur_kernel.setter
    def blur_kernel(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def brightness_bins(self) -> int:
        """
        bins of (R + G + B) / 3
        """
    @brightness_bins.setter
    def brightness_bins(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def chroma_bins(self) -> int:
        """
        bins of each of r and g (chromaticity)
        """
    @chroma_bins.setter
    def chroma_bins(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def edge_gap(self) -> int:
        """
        an edge pixel is floor within a non-floor run this short with floor at both ends [px]
        """
    @edge_gap.setter
    def edge_gap(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def edge_threshold(self) -> float:
        """
        brightness spread over 3 x 3 above which a pixel is an edge, not learned [grey levels]; 0: off
        """
    @edge_threshold.setter
    def edge_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def median_kernel(self) -> int:
        """
        odd median filter of the binary [px]
        """
    @median_kernel.setter
    def median_kernel(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_share(self) -> float:
        """
        a pixel is floor when the learned floor's share in its bin and the next ones reaches this
        """
    @min_share.setter
    def min_share(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def region_height(self) -> float:
        """
        reference region: bottom share of the rows
        """
    @region_height.setter
    def region_height(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def region_width(self) -> float:
        """
        reference region: middle share of the columns
        """
    @region_width.setter
    def region_width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sharp_rows(self) -> float:
        """
        top share of the rows (the far floor) also read by the unblurred colour [-]; 0: off
        """
    @sharp_rows.setter
    def sharp_rows(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def update_rate(self) -> float:
        """
        weight of a new look's reference pixels
        """
    @update_rate.setter
    def update_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FloorAppearance:
    """
    Floor appearance model: learns the floor in front of the robot, reads frames as floor (255) or not (0). Holds the GIL throughout: safe to share between threads.
    """
    def __init__(self, params: FloorAppearanceParams = ...) -> None:
        """
        params: the histogram's bins, the reference region and the floor share (FloorAppearanceParams).
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def classify(self, image: numpy.ndarray) -> numpy.typing.NDArray[numpy.uint8]:
        """
        The binary image (h, w) uint8: 255 where the frame reads as the learned floor.
        """
    def learn(self, image: numpy.ndarray, mask: typing.Any = None, only_floor: bool = False) -> int:
        """
        Learns the floor of the BGR or grey `image` from the mask's non-zero pixels (None: the reference region); only_floor: only pixels that already read as floor. Returns the number of pixels learned.
        """
    def region(self, width: typing.SupportsInt | typing.SupportsIndex, height: typing.SupportsInt | typing.SupportsIndex) -> tuple[int, int, int, int]:
        """
        The reference region (x, y, width, height) of an image of this size.
        """
    def reset(self) -> None:
        ...
    @property
    def learned(self) -> bool:
        ...
    @property
    def params(self) -> FloorAppearanceParams:
        ...
class Pipeline:
    """
    Algorithm 2: camera frame -> binary image (free floor 255). run() releases the GIL; a
    Pipeline is safe to share: concurrent calls take turns (its working buffers are reused, so
    a frame of the same size allocates nothing), each getting the image a private Pipeline
    gives. For frames in parallel, one Pipeline per thread.
    """
    def __init__(self, params: PipelineParams = ...) -> None:
        """
        Algorithm 2 with the given settings.
        
        Args:
            params: blur, contrast, threshold method and free side (PipelineParams, validated).
        """
    def __repr__(self) -> str:
        ...
    def run(self, image: numpy.ndarray) -> numpy.typing.NDArray[numpy.uint8]:
        """
        Runs Algorithm 2 on one frame.
        
        Args:
            image: the camera frame, (h, w, 3) BGR or (h, w) grey uint8; it is not copied.
        
        Returns:
            numpy.ndarray: the binary image (h, w) uint8, 255 on free floor, 0 elsewhere.
        
        Raises:
            ConfigError: an empty image, a wrong dtype or shape.
        """
    def run_stages(self, image: numpy.ndarray) -> dict:
        """
        Every stage's output as a dict of arrays, with the threshold used; image: the camera frame,
        (h, w, 3) BGR or (h, w) grey uint8.
        """
    def time_run(self, image: numpy.ndarray, repeats: typing.SupportsInt | typing.SupportsIndex = 100) -> float:
        """
        Mean seconds per run() measured in C++ (for benchmarks: no Python in the loop).
        
        Args:
            image: the frame, as for run().
            repeats: the runs timed (after one untimed run).
        """
    @property
    def params(self) -> PipelineParams:
        ...
class CameraModel:
    """
    Image <-> floor; robot frame x right, y forward, z up [m]
    """
    def __repr__(self) -> str:
        ...
    def floor_to_image(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> typing.Any:
        """
        Pixel (u, v) of the floor point (x right, y forward) [m], or None
        """
    def floor_to_image_many(self, points: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.f_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        N x 2 floor points -> N x 2 pixels (NaN where not visible)
        """
    def image_to_floor(self, u: typing.SupportsFloat | typing.SupportsIndex, v: typing.SupportsFloat | typing.SupportsIndex) -> typing.Any:
        """
        Floor point (x, y) [m] seen at pixel (u, v), or None
        """
    def image_to_floor_many(self, pixels: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.f_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        N x 2 pixels -> N x 2 floor points (NaN where not on the floor)
        """
    def project(self, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Any:
        """
        Pixel (u, v) of a 3-D point of the robot frame, or None
        """
    def ray(self, u: typing.SupportsFloat | typing.SupportsIndex, v: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Unit viewing ray of the pixel (u, v) (robot frame)
        """
    def save(self, path: str) -> None:
        """
        Writes the camera file to `path`.
        """
    def to_json(self, indent: typing.SupportsInt | typing.SupportsIndex = 2) -> str:
        """
        The camera file's text; indent: spaces (-1: one line).
        """
    @property
    def centre(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def height(self) -> int:
        ...
    @property
    def width(self) -> int:
        ...
class FloorAngleParams:
    """
    The paper's camera measurements (eq. 20)
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['height', 'blind_distance', 'view_depth', 'lateral_reach', 'width', 'height_px']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, height: float = 0.5, blind_distance: float = 0.4, view_depth: float = 2.6, lateral_reach: float = 0.45, width: int = 320, height_px: int = 240) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            height: h [m]
            blind_distance: y_b [m]
            view_depth: y_l [m]
            lateral_reach: x_l [m]
            width: S_x [px]
            height_px: S_y [px]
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
    def blind_distance(self) -> float:
        """
        y_b [m]
        """
    @blind_distance.setter
    def blind_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def height(self) -> float:
        """
        h [m]
        """
    @height.setter
    def height(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def height_px(self) -> int:
        """
        S_y [px]
        """
    @height_px.setter
    def height_px(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def lateral_reach(self) -> float:
        """
        x_l [m]
        """
    @lateral_reach.setter
    def lateral_reach(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def view_depth(self) -> float:
        """
        y_l [m]
        """
    @view_depth.setter
    def view_depth(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width(self) -> int:
        """
        S_x [px]
        """
    @width.setter
    def width(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class FloorAngleCamera(CameraModel):
    """
    The camera of eq. 20-22 (equal angle per pixel)
    """
    def __init__(self, params: FloorAngleParams = ...) -> None:
        """
        params: the camera's height, blind distance, view depth, lateral reach and size (eq. 20).
        """
    @property
    def alpha(self) -> float:
        ...
    @property
    def beta(self) -> float:
        ...
    @property
    def gamma(self) -> float:
        ...
    @property
    def params(self) -> FloorAngleParams:
        ...
class PinholeParams:
    """
    Pinhole intrinsics (OpenCV), distortion and mounting
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['width', 'height', 'fx', 'fy', 'cx', 'cy', 'k1', 'k2', 'p1', 'p2', 'k3', 'position', 'tilt']
    @staticmethod
    def from_fov(*, width: typing.SupportsInt | typing.SupportsIndex, height: typing.SupportsInt | typing.SupportsIndex, horizontal_fov: typing.SupportsFloat | typing.SupportsIndex, camera_height: typing.SupportsFloat | typing.SupportsIndex, tilt: typing.SupportsFloat | typing.SupportsIndex) -> PinholeParams:
        """
        Square pixels, centred principal point, from the horizontal field of view.
        
        Args:
            width: the image width [px].
            height: the image height [px].
            horizontal_fov: the horizontal field of view [rad].
            camera_height: the camera centre's height above the floor [m].
            tilt: the downward pitch [rad].
        """
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, width: int = 320, height: int = 240, fx: float = 160.0, fy: float = 160.0, cx: float = 159.5, cy: float = 119.5, k1: float = 0.0, k2: float = 0.0, p1: float = 0.0, p2: float = 0.0, k3: float = 0.0, position: numpy.ndarray = ..., tilt: float = 0.5) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            width: see the attribute
            height: see the attribute
            fx: see the attribute
            fy: see the attribute
            cx: see the attribute
            cy: see the attribute
            k1: see the attribute
            k2: see the attribute
            p1: see the attribute
            p2: see the attribute
            k3: see the attribute
            position: camera centre in the robot frame [m]
            tilt: downward pitch [rad]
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
    def cx(self) -> float:
        ...
    @cx.setter
    def cx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cy(self) -> float:
        ...
    @cy.setter
    def cy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fx(self) -> float:
        ...
    @fx.setter
    def fx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fy(self) -> float:
        ...
    @fy.setter
    def fy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def height(self) -> int:
        ...
    @height.setter
    def height(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def k1(self) -> float:
        ...
    @k1.setter
    def k1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k2(self) -> float:
        ...
    @k2.setter
    def k2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k3(self) -> float:
        ...
    @k3.setter
    def k3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p1(self) -> float:
        ...
    @p1.setter
    def p1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p2(self) -> float:
        ...
    @p2.setter
    def p2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        camera centre in the robot frame [m]
        """
    @position.setter
    def position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def tilt(self) -> float:
        """
        downward pitch [rad]
        """
    @tilt.setter
    def tilt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width(self) -> int:
        ...
    @width.setter
    def width(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class PinholeCamera(CameraModel):
    """
    Pinhole camera (OpenCV's conventions)
    """
    def __init__(self, params: PinholeParams = ...) -> None:
        """
        params: intrinsics, distortion and mounting (PinholeParams).
        """
    @property
    def params(self) -> PinholeParams:
        ...
class PlanStatus:
    """
    Members:
    
      ok
    
      no_path
    
      bad_image
    
      bad_goal
    
      failed : an internal error; ImagePath.message says which
    """
    __members__: typing.ClassVar[dict[str, PlanStatus]]
    bad_goal: typing.ClassVar[PlanStatus]
    bad_image: typing.ClassVar[PlanStatus]
    failed: typing.ClassVar[PlanStatus]
    no_path: typing.ClassVar[PlanStatus]
    ok: typing.ClassVar[PlanStatus]
    @typing.overload
    def __eq__(self, other: PlanStatus) -> bool:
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
    def __ne__(self, other: PlanStatus) -> bool:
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
class PlannerParams:
    """
    Settings of the image-plane planner
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['half_width', 'margin', 'grid_columns', 'max_heading', 'max_lateral_cells', 'preferred_clearance', 'clearance_weight', 'length_weight', 'min_length', 'smoothing']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, half_width: float = 0.2, margin: float = 0.05, grid_columns: int = 80, max_heading: float = 1.0, max_lateral_cells: int = 24, preferred_clearance: float = 0.4, clearance_weight: float = 0.5, length_weight: float = 0.25, min_length: float = 0.5, smoothing: int = 2) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            half_width: [m]
            margin: [m]
            grid_columns: see the attribute
            max_heading: [rad]
            max_lateral_cells: see the attribute
            preferred_clearance: [m]
            clearance_weight: see the attribute
            length_weight: see the attribute
            min_length: [m]
            smoothing: see the attribute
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
    def clearance_weight(self) -> float:
        ...
    @clearance_weight.setter
    def clearance_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def grid_columns(self) -> int:
        ...
    @grid_columns.setter
    def grid_columns(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def half_width(self) -> float:
        """
        [m]
        """
    @half_width.setter
    def half_width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def length_weight(self) -> float:
        ...
    @length_weight.setter
    def length_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def margin(self) -> float:
        """
        [m]
        """
    @margin.setter
    def margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_heading(self) -> float:
        """
        [rad]
        """
    @max_heading.setter
    def max_heading(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_lateral_cells(self) -> int:
        ...
    @max_lateral_cells.setter
    def max_lateral_cells(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_length(self) -> float:
        """
        [m]
        """
    @min_length.setter
    def min_length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    def smoothing(self) -> int:
        ...
    @smoothing.setter
    def smoothing(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class ImagePath:
    """
    A planned path
    """
    def __bool__(self) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def cost(self) -> float:
        ...
    @property
    def floor(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def length(self) -> float:
        ...
    @property
    def message(self) -> str:
        """
        what went wrong (bad_image, bad_goal, failed)
        """
    @property
    def pixels(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def status(self) -> PlanStatus:
        ...
    @property
    def waypoints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
class ImagePlanner:
    """
    Path planning in the binary image (sect. 4.2). plan() releases the GIL; a planner is
    safe to share: concurrent calls take turns (its cell grids are reused), each getting the
    path a private planner gives; clear_cells and free_cells show the last plan of any thread.
    """
    def __init__(self, camera: CameraModel, params: PlannerParams = ...) -> None:
        """
        camera: the model mapping the image to the floor; params: the planner's settings.
        """
    def __repr__(self) -> str:
        """
        ``ClassName(field=value, ...)`` over the object's public properties.
        """
    def plan(self, binary: numpy.ndarray, goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> ImagePath:
        """
        Plans in `binary` (the pipeline's (h, w) uint8 image, 255 free) toward goal = (x right,
        y forward) [m]; status no_path when blocked
        """
    @property
    def cell_size(self) -> int:
        ...
    @property
    def clear_cells(self) -> numpy.typing.NDArray[numpy.uint8]:
        ...
    @property
    def free_cells(self) -> numpy.typing.NDArray[numpy.uint8]:
        ...
    @property
    def grid_cols(self) -> int:
        ...
    @property
    def grid_rows(self) -> int:
        ...
    @property
    def offset(self) -> int:
        ...
    @property
    def params(self) -> PlannerParams:
        ...
def adjust_contrast(image: numpy.ndarray, method: ContrastMethod = ContrastMethod.linear, gain: typing.SupportsFloat | typing.SupportsIndex = 1.5, pivot: typing.SupportsFloat | typing.SupportsIndex = 128.0) -> numpy.typing.NDArray[numpy.uint8]:
    """
    Step 4: contrast adjustment.
    
    Args:
        image: a grey (h, w) uint8 image.
        method: none, linear (pivot + gain * (I - pivot), clipped) or equalize (histogram).
        gain: the linear method's gain.
        pivot: the grey level the linear method keeps.
    """
def camera_from_json(text: str, source: str = '') -> CameraModel:
    """
    A camera from a camera file's text; `source` names it in errors.
    """
def contrast_table(gain: typing.SupportsFloat | typing.SupportsIndex, pivot: typing.SupportsFloat | typing.SupportsIndex) -> typing.Any:
    """
    The 256-entry table of the linear contrast adjustment with this gain and pivot (grey level).
    """
def gaussian_blur(image: numpy.ndarray, kernel: typing.SupportsInt | typing.SupportsIndex = 5, sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> numpy.typing.NDArray[numpy.uint8]:
    """
    Step 3: Gaussian blur.
    
    Args:
        image: a grey (h, w) uint8 image.
        kernel: the odd kernel size [px].
        sigma: the Gaussian's standard deviation [px] (0: from the kernel size, as OpenCV).
    """
def geometric_mean_filter(image: numpy.ndarray, kernel: typing.SupportsInt | typing.SupportsIndex = 3) -> numpy.typing.NDArray[numpy.uint8]:
    """
    Step 5: round(exp(window mean of ln(1 + I)) - 1); image: grey (h, w) uint8; kernel: the odd window [px].
    """
def get_num_threads() -> int:
    ...
def load_camera(path: str) -> CameraModel:
    """
    Reads the camera file at `path`.
    """
def save_camera(camera: CameraModel, path: str) -> None:
    """
    Writes `camera` to the file `path`.
    """
def segment(image: numpy.ndarray, params: PipelineParams = ...) -> tuple[numpy.typing.NDArray[numpy.uint8], float, bool]:
    """
    Step 6: (binary, threshold, single_class); image: grey (h, w) uint8; params: the threshold
    method, level and free side (PipelineParams).
    """
def set_num_threads(threads: typing.SupportsInt | typing.SupportsIndex) -> None:
    """
    Threads OpenCV may use inside the C++ core (cv::setNumThreads); threads: 0 serial, -1 the default.
    """
def to_grey(image: numpy.ndarray) -> numpy.typing.NDArray[numpy.uint8]:
    """
    Step 2: BGR to grey (cv::cvtColor COLOR_BGR2GRAY); image: (h, w, 3) BGR or (h, w) grey uint8.
    """
