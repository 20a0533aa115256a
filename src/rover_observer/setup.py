"""The rover_observer package (ament_python)."""
from setuptools import find_packages, setup

package_name = 'rover_observer'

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
    description='DAC disturbance observer (eqs. 29-31) and rough-terrain detector.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'dac_observer = rover_observer.observer_node:main'
        ],
    },
)
