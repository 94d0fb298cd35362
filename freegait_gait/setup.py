from glob import glob

from setuptools import find_packages, setup

package_name = "freegait_gait"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*")),
        ("share/" + package_name + "/launch", glob("launch/*.launch.py")),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="freegait developers",
    maintainer_email="freegait@example.org",
    description="Gait node: gait state, stepping rule, CCN recovery, tripod reference (SPEC §2).",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "gait_node = freegait_gait.start:gait_node",
            "launch_graph = freegait_gait.launcher:main",
            "heading = freegait_gait.start:heading",
            "status = freegait_gait.start:status",
            "record = freegait_gait.start:record",
            "bag_summary = freegait_gait.record:summary_main",
        ],
    },
)
