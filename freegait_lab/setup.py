from setuptools import find_packages, setup

package_name = "freegait_lab"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="freegait developers",
    maintainer_email="freegait@example.org",
    description="The laboratory: the paper's experiment in-process, its figures, studies and "
    "benchmarks (SPEC §5).",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "compare_gaits = freegait_lab.compare:main",
            "step_diagram = freegait_lab.diagram:main",
            "learning_curve = freegait_lab.learning_curve:main",
            "fleet_learning = freegait_lab.fleet_learning:main",
            "top_rules = freegait_lab.top_rules:main",
            "benchmark = freegait_lab.benchmark:main",
            "graph_bench = freegait_lab.start:graph_bench",
            "bag_plot = freegait_lab.bag_plot:main",
            "diagnose = freegait_lab.diagnose:main",
            "baselines = freegait_lab.baselines:main",
            "physics = freegait_lab.physics:main",
            "bridge = freegait_lab.bridge:main",
            "body_picture = freegait_lab.body_picture:main",
            "policy_search = freegait_lab.policy_search:main",
            "stability_rules = freegait_lab.stability_rules:main",
        ],
    },
)
