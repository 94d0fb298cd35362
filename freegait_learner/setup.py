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
    description="Partial-rule learner (SPEC §3) and the paper's experiment (SPEC §5).",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "compare_gaits = freegait_learner.compare:main",
            "step_diagram = freegait_learner.diagram:main",
            "learning_curve = freegait_learner.learning_curve:main",
            "fleet_learning = freegait_learner.fleet_learning:main",
            "learner_node = freegait_learner.start:learner_node",
            "top_rules = freegait_learner.top_rules:main",
            "benchmark = freegait_learner.benchmark:main",
            "bag_plot = freegait_learner.bag_plot:main",
            "diagnose = freegait_learner.diagnose:main",
            "baselines = freegait_learner.baselines:main",
            "physics = freegait_learner.physics:main",
            "bridge = freegait_learner.bridge:main",
            "body_picture = freegait_learner.body_picture:main",
            "policy_search = freegait_learner.policy_search:main",
        ],
        # the gait node's `learned` strategy (freegait_gait finds it without depending on us)
        "freegait_gait.strategies": ["learned = freegait_learner.learned:Learned"],
    },
)
