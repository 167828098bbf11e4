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
        """
        Opens (truncates) the file and writes the magic and the header.
        
        Args:
            path: the file.
            params: the profile and when chunks are written out (WriterParams).
        
        Raises:
            ConfigError: a file that cannot be written, naming the path.
        """
    def __repr__(self) -> str:
        ...
    def add_channel(self, *, topic: str, schema_id: typing.SupportsInt | typing.SupportsIndex, message_encoding: str, metadata: collections.abc.Mapping[str, str] = {}) -> int:
        """
        Adds a channel; returns its id.
        
        Args:
            topic: the topic, e.g. '/camera/image'.
            schema_id: the id add_schema returned.
            message_encoding: the messages' encoding, e.g. 'cdr'.
            metadata: free key-value text kept with the channel.
        """
    def add_schema(self, *, name: str, encoding: str, data: str) -> int:
        """
        Adds a schema; returns its id (>= 1).
        
        Args:
            name: the message type, e.g. 'sensor_msgs/msg/Image'.
            encoding: the schema's encoding, e.g. 'ros2msg'.
            data: the schema's text (the .msg definition with its dependencies).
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
        Writes a message into the open chunk (written out and flushed when it is full).
        
        Args:
            channel_id: the id add_channel returned.
            log_time: the log time [ns].
            data: the serialised message (CDR for ROS 2).
            publish_time: the publish time [ns] (default: log_time).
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
    
    Args:
        result: the NavResult of Navigator.run (or of a PilotPolicy).
        path: the file to write.
        simulated: also log /pose/true (the simulation's true pose).
    
    Releases the GIL while writing: runs written from several threads go in parallel (each call
    writes a copy of its result, taken before the GIL is released).
    """
