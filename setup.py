from glob import glob
from pathlib import Path

from setuptools import find_packages, setup

package_name = "mpv_planner"

setup(
    name=package_name,
    version="0.1.0",
    description="Fault-tolerant motion planning for manipulators by Minimal Path Violation, as a ROS 2 Jazzy node",
    long_description=open("README.md").read(),
    long_description_content_type="text/markdown",
    license="BSD-3-Clause",
    python_requires=">=3.10",
    packages=find_packages(exclude=["test", "test.*"]),
    package_data={"mpv_planner": ["py.typed"]},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/robots", sorted(glob("robots/*.urdf"))),
        ("share/" + package_name + "/config", sorted(glob("config/*.yaml"))),
        *[
            ("share/" + package_name + "/" + d, sorted(f for f in glob(d + "/*") if Path(f).is_file()))
            for d in sorted({str(Path(f).parent) for f in glob("config/motionbenchmaker/**/*", recursive=True)})
        ],
    ],
    install_requires=[
        "numpy>=1.24",
        "scipy>=1.10",
        "python-fcl>=0.7",
        "yourdfpy>=0.0.56",
        "trimesh>=4",
        "pycollada>=0.8",
        "ompl>=2.0",
        "pyyaml>=6",
        "matplotlib>=3.7",
        "threadpoolctl>=3.1",
        "numba>=0.60",
    ],
    extras_require={
        "ros": ["ros-jazzy-rclpy[fastrtps]", "ros-jazzy-common-interfaces", "mcap-ros2-support>=0.5"],
        "test": ["pytest>=7", "hypothesis>=6", "ruff==0.17.7", "mypy==2.4.1", "types-PyYAML", "import-linter>=2.1"],
        "bench": ["dask[distributed]>=2024.1", "toppra>=0.6"],
        "robots": ["example-robot-data>=4"],
    },
    zip_safe=True,
    maintainer="mpv_planner developers",
    maintainer_email="mpv_planner@example.invalid",
    tests_require=["pytest"],
    entry_points={
        "console_scripts": [
            "mpv = mpv_planner.cli:main",
            "mpv_planner_node = mpv_planner.ros.node:main",
        ],
    },
)
