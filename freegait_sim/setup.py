from glob import glob

from setuptools import find_packages, setup

package_name = "freegait_sim"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*")),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="freegait developers",
    maintainer_email="freegait@example.org",
    description="Simulated Genghis-like hexapod for the freegait graph (SPEC §1).",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "sim_node = freegait_sim.start:sim_node",
            "tripod_probe = freegait_sim.start:tripod_probe",
            "conformance = freegait_sim.conformance:main",
        ],
    },
)
