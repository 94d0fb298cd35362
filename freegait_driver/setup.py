from glob import glob

from setuptools import find_packages, setup

package_name = "freegait_driver"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={package_name: ["models/*.xml"]},  # the MuJoCo body, next to its code
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*")),
        ("share/" + package_name + "/rviz", glob("rviz/*")),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="freegait developers",
    maintainer_email="freegait@example.org",
    description="The hexapod's hardware driver over a small hardware interface (SPEC §4).",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "driver_node = freegait_driver.start:driver_node",
            "mjcf = freegait_driver.mjcf:main",
            "ros2_control_body = freegait_driver.start:ros2_control_body",
            "calibrate_contact = freegait_driver.start:calibrate_contact",
        ],
        # hardware implementations, by name (the driver node's `hardware` parameter)
        "freegait_driver.hardware": [
            "sim = freegait_driver.sim_hardware:SimHardware",
            "mujoco = freegait_driver.mujoco_hardware:MujocoHardware",
            "ros2_control = freegait_driver.ros2_control:Ros2ControlHardware",
        ],
    },
)
