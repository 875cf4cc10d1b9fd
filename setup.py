# catkin's setup.py (catkin_python_setup() in CMakeLists.txt runs it): the Python package
# under src/, installed into the devel and install spaces beside the generated messages.
# Not for `pip install`: catkin supplies the version and dependencies from package.xml.
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(
    packages=["edenet_localization", "edenet_localization.edenet", "edenet_localization.evaluation",
              "edenet_localization.evaluation.methods"],
    package_dir={"": "src"}))
