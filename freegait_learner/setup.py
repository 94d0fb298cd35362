from glob import glob

from setuptools import find_packages, setup

package_name = "freegait_learner"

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
    description="The partial-rule learner (SPEC §3), its Q-learning baseline and its node.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "learner_node = freegait_learner.start:learner_node",
        ],
        # the gait node's `learned` strategy (freegait_gait finds it without depending on us)
        "freegait_gait.strategies": ["learned = freegait_learner.learned:Learned"],
    },
)
