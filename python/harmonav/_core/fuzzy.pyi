"""
Membership functions, fuzzy partitions and Takagi-Sugeno systems (eq. 7)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['MAX_MFS_PER_INPUT', 'MAX_RULES', 'MFType', 'MembershipFunction', 'Partition', 'TSSystem']
class MFType:
    """
    Kind of membership function
    
    Members:
    
      triangle
    
      gaussian
    
      sigmoid
    """
    __members__: typing.ClassVar[dict[str, MFType]]
    gaussian: typing.ClassVar[MFType]
    sigmoid: typing.ClassVar[MFType]
    triangle: typing.ClassVar[MFType]
    @typing.overload
    def __eq__(self, other: MFType) -> bool:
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
    def __ne__(self, other: MFType) -> bool:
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
class MembershipFunction:
    """
    A membership function mu(x) in [0, 1]: triangle, Gaussian or sigmoid
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def gaussian(*, center: typing.SupportsFloat | typing.SupportsIndex, sigma: typing.SupportsFloat | typing.SupportsIndex) -> MembershipFunction:
        """
        exp(-((x - center) / sigma)^2 / 2)
        """
    @staticmethod
    def sigmoid(*, slope: typing.SupportsFloat | typing.SupportsIndex, center: typing.SupportsFloat | typing.SupportsIndex) -> MembershipFunction:
        """
        1 / (1 + exp(-slope (x - center)))
        """
    @staticmethod
    def triangle(*, a: typing.SupportsFloat | typing.SupportsIndex, b: typing.SupportsFloat | typing.SupportsIndex, c: typing.SupportsFloat | typing.SupportsIndex) -> MembershipFunction:
        """
        0 outside (a, c), 1 at the peak b, linear in between
        """
    @typing.overload
    def __call__(self, x: typing.SupportsFloat | typing.SupportsIndex) -> float:
        ...
    @typing.overload
    def __call__(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    def __eq__(self, arg0: MembershipFunction) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def parameters(self) -> list[float]:
        ...
    @property
    def type(self) -> MFType:
        ...
class Partition:
    """
    The fuzzy partition of one scaled input: a triangular partition of [-1, 1] with structural
    flags (sect. 3.1), or a list of membership functions
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def from_functions(*, functions: collections.abc.Sequence[MembershipFunction]) -> Partition:
        ...
    @staticmethod
    def triangular(*, inner_peaks: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], inner_flags: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = []) -> Partition:
        """
        Outer peaks fixed at -1 and 1; inner peaks strictly increasing in (-1, 1); an inner MF is
        present when its flag is >= 0.5. Each present MF reaches the peaks of its present neighbours.
        """
    @staticmethod
    def uniform(*, mf_count: typing.SupportsInt | typing.SupportsIndex) -> Partition:
        """
        mf_count evenly spaced triangular MFs on [-1, 1]
        """
    def __eq__(self, arg0: Partition) -> bool:
        ...
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def active(self, j: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    @typing.overload
    def membership(self, j: typing.SupportsInt | typing.SupportsIndex, x: typing.SupportsFloat | typing.SupportsIndex) -> float:
        ...
    @typing.overload
    def membership(self, j: typing.SupportsInt | typing.SupportsIndex, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    def support(self, j: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        MF j as (left foot, peak, right foot), reaching the nearest present neighbours
        """
    @property
    def active_count(self) -> int:
        ...
    @property
    def functions(self) -> list[MembershipFunction]:
        ...
    @property
    def inner_flags(self) -> list[float]:
        ...
    @property
    def inner_peaks(self) -> list[float]:
        ...
    @property
    def is_triangular(self) -> bool:
        ...
    @property
    def peaks(self) -> list[float]:
        ...
    @property
    def size(self) -> int:
        """
        number of MFs, absent ones included
        """
class TSSystem:
    """
    Zero-order Takagi-Sugeno fuzzy system (eq. 7): u = g_u * theta^T xi(g .* x), product
    t-norm, complete rule base numbered row-major (first input slowest).
    Immutable once built: evaluate_many() releases the GIL and is safe from many threads.
    """
    __hash__: typing.ClassVar[None] = None
    singletons: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]
    @staticmethod
    def from_fis(path_or_text: typing.Any) -> TSSystem:
        """
        The zero-order Sugeno system of a MATLAB .fis file (a path) or of .fis text (MATLAB, fuzzylite's
        FisExporter or to_fis). Inputs whose MFs form a triangular partition of a range symmetric about 0
        come back as triangular partitions with gain 1 / (range end); other trimf, gaussmf and sigmf MFs
        are kept as they are. Raises ConfigError naming the section, line and construct that cannot be
        represented (mamdani, linear outputs, min t-norm, OR or negated rules, weights, an incomplete
        rule base, other MF types). from_fis(s.to_fis()) evaluates as s does.
        
        Args:
            path_or_text: a path (str or os.PathLike) of a .fis file, or the .fis text itself (a str
                holding a newline or a [System] header).
        
        Returns:
            TSSystem: the system, taking the .fis file's raw inputs.
        """
    def __eq__(self, arg0: TSSystem) -> bool:
        ...
    def __init__(self, *, inputs: collections.abc.Sequence[Partition], singletons: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], input_gains: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, output_gain: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        """
        A zero-order Takagi-Sugeno system (eq. 7).
        
        Args:
            inputs: one Partition per input (triangular with structural flags, or membership functions).
            singletons: theta, one per rule of the complete rule base (the product of the partition sizes),
                row-major with the first input's MF index slowest.
            input_gains: g, the gain of each input (default all 1): the partitions see g * x.
            output_gain: g_u, multiplying the weighted average.
        
        Raises:
            ConfigError: a singleton count that is not the rule count, non-positive gains.
        """
    def __repr__(self) -> str:
        ...
    def basis(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        the normalised firing strengths xi (one per rule, eq. 7)
        """
    def evaluate(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> float:
        """
        u_c at one input vector
        """
    def evaluate_many(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        u_c at every row of an (m, inputs) array
        """
    def rule_active(self, rule: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def rule_antecedents(self, rule: typing.SupportsInt | typing.SupportsIndex) -> list[int]:
        ...
    def rule_index(self, mf_indices: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> int:
        ...
    def to_c_header(self, *, symbol: str) -> str:
        """
        self-contained C99 header defining double <symbol>(const double *inputs)
        """
    def to_fis(self, *, name: str = 'harmonav', input_names: collections.abc.Sequence[str] = [], output_name: str = 'u') -> str:
        """
        MATLAB .fis text (sugeno, prod, wtaver) taking raw inputs
        """
    @property
    def active_rule_count(self) -> int:
        ...
    @property
    def input_count(self) -> int:
        ...
    @property
    def input_gains(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def inputs(self) -> list[Partition]:
        ...
    @property
    def output_gain(self) -> float:
        ...
    @property
    def rule_count(self) -> int:
        ...
MAX_MFS_PER_INPUT: int = 1000
MAX_RULES: int = 1000000
