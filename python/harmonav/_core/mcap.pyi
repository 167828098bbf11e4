"""
MCAP files with ROS 2 messages: the writer and navigation run logs
"""
from __future__ import annotations
import collections.abc
import harmonav._core.nav
import typing
__all__: list[str] = ['Writer', 'WriterParams', 'write_run']
class WriterParams:
    """
    Options of an MCAP writer
    """
    __hash__: typing.ClassVar[None] = None
    fields: typing.ClassVar[list] = ['profile', 'chunk_size', 'flush_interval']
    def __eq__(self, arg0: typing.Any) -> bool:
        ...
    def __init__(self, *, profile: str = 'ros2', chunk_size: int = 1048576, flush_interval: float = 1.0) -> None:
        """
        Keyword-only; every field defaults to the C++ default (shown).
        
        Args:
            profile: Header.profile ('ros2': CDR messages with ros2msg schemas)
            chunk_size: a chunk is written when its records reach this size [bytes]
            flush_interval: ... or when it spans this much log time [s] (0: size only)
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
    def chunk_size(self) -> int:
        """
        a chunk is written when its records reach this size [bytes]
        """
    @chunk_size.setter
    def chunk_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def flush_interval(self) -> float:
        """
        ... or when it spans this much log time [s] (0: size only)
        """
    @flush_interval.setter
    def flush_interval(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def profile(self) -> str:
        """
        Header.profile ('ros2': CDR messages with ros2msg schemas)
        """
    @profile.setter
    def profile(self, arg0: str) -> None:
        ...
class Writer:
    """
    Writes an MCAP file: schemas, channels and chunked, indexed messages; the summary and
    footer on close(). A context manager. Not thread-safe: one writer per thread.
    """
    def __enter__(self) -> Writer:
        ...
    def __exit__(self, *args) -> None:
        ...
    def __init__(self, path: str, params: WriterParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def add_channel(self, *, topic: str, schema_id: typing.SupportsInt | typing.SupportsIndex, message_encoding: str, metadata: collections.abc.Mapping[str, str] = {}) -> int:
        """
        a channel on topic with a schema id and message encoding ('cdr'); returns its id
        """
    def add_schema(self, *, name: str, encoding: str, data: str) -> int:
        """
        a schema (name e.g. 'sensor_msgs/msg/Image', encoding 'ros2msg', its text); returns its id
        """
    def close(self) -> None:
        """
        finishes the file (summary, footer); idempotent
        """
    def flush(self) -> None:
        """
        writes the open chunk out
        """
    def write(self, channel_id: typing.SupportsInt | typing.SupportsIndex, log_time: typing.SupportsInt | typing.SupportsIndex, data: bytes, *, publish_time: typing.SupportsInt | typing.SupportsIndex | None = None) -> None:
        """
        a message; times in nanoseconds
        """
    @property
    def is_open(self) -> bool:
        ...
    @property
    def message_count(self) -> int:
        ...
    @property
    def path(self) -> str:
        ...
def write_run(result: harmonav._core.nav.NavResult, path: str, *, simulated: bool = True) -> int:
    """
    Writes a navigation run as MCAP with ROS 2 messages (docs/mcap.md): /camera/image and
    /camera/binary (sensor_msgs/Image, the looks that kept their frames), /path/planned and
    /path/tracked (nav_msgs/Path), /pose and, when simulated, /pose/true
    (geometry_msgs/PoseStamped), /wheels/command (std_msgs/Float64MultiArray, m/s) and
    /wheels/encoders (std_msgs/Int32MultiArray, cumulative pulses). Returns the message count.
    """
