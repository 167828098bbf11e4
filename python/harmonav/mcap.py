"""MCAP files with ROS 2 messages, for Foxglove and the ROS 2 tools (docs/mcap.md).

:func:`write_run` writes a navigation run (what ``harmonav navigate --mcap`` does);
:class:`Writer` is the container writer it uses (schemas, channels, chunked and indexed
messages), for logs of your own.
"""

from ._core.mcap import Writer, WriterParams, write_run

__all__ = ["TOPICS", "Writer", "WriterParams", "write_run"]

#: The topics of a run log and their ROS 2 message types.
TOPICS = {
    "/camera/image": "sensor_msgs/msg/Image",
    "/camera/binary": "sensor_msgs/msg/Image",
    "/path/planned": "nav_msgs/msg/Path",
    "/path/tracked": "nav_msgs/msg/Path",
    "/pose": "geometry_msgs/msg/PoseStamped",
    "/pose/true": "geometry_msgs/msg/PoseStamped",
    "/wheels/command": "std_msgs/msg/Float64MultiArray",
    "/wheels/encoders": "std_msgs/msg/Int32MultiArray",
}
