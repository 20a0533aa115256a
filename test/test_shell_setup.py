"""`source setup.bash` (after `make build`) sets up a bare shell for the nodes and `python -m`."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from support.build import wait_for_build

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.skipif(shutil.which('bash') is None, reason='needs bash')
def test_setup_bash_gives_a_bare_shell_the_packages_the_wheels_and_the_index() -> None:
    wait_for_build()  # make test builds install/ beside the tests
    if not (ROOT / 'install' / 'setup.bash').is_file():
        pytest.skip('needs a colcon install (make build)')
    script = (
        'source setup.bash && '
        'python -c "import rclpy, rover_sim, rover_bringup.launcher; '
        'from ament_index_python.packages import get_package_share_directory as s; '
        'print(s(\'rover_bringup\')); print(s(\'geometry_msgs\'))" && '
        'install/lib/rover_bringup/headless_run --help >/dev/null && echo ok')
    proc = subprocess.run(['env', '-i', f'HOME={Path.home()}', 'PATH=/usr/bin:/bin', 'bash',
                           '-c', script], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    share, msgs, ok = proc.stdout.split()
    assert share == str(ROOT / 'install' / 'share' / 'rover_bringup')
    assert msgs.startswith(str(ROOT / '.venv')) and ok == 'ok'


def test_setup_bash_says_to_build_first(tmp_path: Path) -> None:
    shutil.copy(ROOT / 'setup.bash', tmp_path / 'setup.bash')
    proc = subprocess.run(['bash', '-c', 'source setup.bash'], cwd=tmp_path,
                          capture_output=True, text=True, timeout=30)
    assert proc.returncode == 1 and "run 'make build'" in proc.stderr
