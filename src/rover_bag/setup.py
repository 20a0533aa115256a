"""The rover_bag package (ament_python)."""
from setuptools import find_packages, setup

package_name = 'rover_bag'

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
    description=('rosbag2-compatible MCAP bags without rosbag2: writer, reader, recovery, '
                 'recorder, player and the bag command; a strict YAML loader.'),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'bag = rover_bag.__main__:main',
        ],
    },
)
