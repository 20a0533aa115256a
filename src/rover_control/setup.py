"""The rover_control package (ament_python)."""
from setuptools import find_packages, setup

package_name = 'rover_control'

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
    description='Dynamic-inversion controller (eqs. 7-20) with LQR gains.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'di_controller = rover_control.controller_node:main'
        ],
    },
)
