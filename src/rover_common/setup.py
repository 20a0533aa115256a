"""The rover_common package (ament_python)."""
from setuptools import find_packages, setup

package_name = 'rover_common'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Rover team',
    maintainer_email='rover-team@example.com',
    description='Shared pure-Python helpers for the rover graph: exact-time synchroniser, '
                'message validation, scenario loading.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
        ],
    },
)
