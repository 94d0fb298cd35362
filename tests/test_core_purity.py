"""The core modules are ROS-free (STYLE.md): importing them must not import rclpy."""

import subprocess
import sys

import pytest

CORE_MODULES = [
    "freegait_msgs.robot",
    "freegait_msgs.params",
    "freegait_msgs.checks",
    "freegait_sim.hexapod",
    "freegait_sim.terrain",
    "freegait_msgs.workspace",
    "freegait_gait.rules",
    "freegait_gait.strategies",
    "freegait_lab.experiment",
    "freegait_learner.partial_rules",
    "freegait_learner.qlearning",
    "freegait_learner.rulefile",
    "freegait_driver.mujoco_body",
    "freegait_driver.mujoco_hardware",
]


@pytest.mark.parametrize("module", CORE_MODULES)
def test_core_module_does_not_import_rclpy(module):
    code = f"import sys, {module}; print('rclpy' in sys.modules, 'rosidl_parser' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]


LEARNER_MUST_NOT_IMPORT = ("freegait_sim", "freegait_driver", "freegait_lab", "mujoco")
"""The learner is the algorithm and its node: the simulator, the driver (and its MuJoCo) and the
laboratory measure it, it never needs them (README, the layout's dependency rules)."""


def imported_packages(package: str, modules: str = "") -> set[str]:
    """The top-level packages that importing ``modules`` of ``package`` (all: every one)
    imports."""
    code = (
        "import importlib, pkgutil, sys\n"
        f"import {package} as p\n"
        f"names = {modules.split()!r} or [m.name for m in pkgutil.iter_modules(p.__path__)]\n"
        "for name in names:\n"
        "    importlib.import_module(f'{p.__name__}.{name}')\n"
        "print(' '.join(sorted({n.split('.')[0] for n in sys.modules})))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return set(out.stdout.split())


def test_the_learner_imports_no_sim_no_driver_no_lab():
    assert not imported_packages("freegait_learner") & set(LEARNER_MUST_NOT_IMPORT)


def test_the_import_check_sees_what_a_package_imports():
    # the lab measures the body: it imports the sim, the driver and MuJoCo (the check can fail)
    assert set(LEARNER_MUST_NOT_IMPORT) <= imported_packages("freegait_lab", "physics")
