"""The rover_sim package (ament_python)."""
from setuptools import find_packages, setup

package_name = 'rover_sim'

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
    description=('Terrain-and-dynamics simulator (eqs. 1-6, 44-45) and range/bearing sensor '
                 '(39-40) of the rough-terrain rover.'),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'simulator = rover_sim.simulator_node:main',
            'range_bearing_sensor = rover_sim.sensor_node:main'
        ],
    },
)
