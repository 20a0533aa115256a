"""The rover_bringup package (ament_python)."""
from glob import glob

from setuptools import find_packages, setup

package_name = 'rover_bringup'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml') + glob('config/*.json')
         + glob('config/*.xml')),
        ('share/' + package_name + '/launch', glob('launch/*.launch.py')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Rover team',
    maintainer_email='rover-team@example.com',
    description=('Launcher, headless runner, recording (with rover_bag), figures, parameters '
                 'and scenarios of the rough-terrain rover.'),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'launch_graph = rover_bringup.launcher:run',
            'headless_run = rover_bringup.headless:main',
            'campaign = rover_bringup.campaign:main',
            'record = rover_bringup.recorder_node:main',
            'play = rover_bringup.player:main',
            'figures = rover_bringup.figures:main',
            'foxglove_bridge = rover_bringup.foxglove_bridge:main',
            'markers = rover_bringup.markers_node:main',
        ],
    },
)
