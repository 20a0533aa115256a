"""The rover_slam package (ament_python)."""
from setuptools import find_packages, setup

package_name = 'rover_slam'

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
    description=('EKF-SLAM (eqs. 37-43) with unknown data association: a sparse O(n^2) EKF '
                 'in numpy (tested against filterpy).'),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'ekf_slam = rover_slam.slam_node:main'
        ],
    },
)
