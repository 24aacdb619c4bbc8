"""cmake --install puts the package into PREFIX/lib/python3.X/site-packages,
where it finds the installed plugins on its own."""

import os
import subprocess
import sys

import pytest


def test_installed_package_finds_the_installed_plugins(tmp_path):
    build = os.environ.get("RL_BUILD_DIR")
    if not build:
        pytest.skip("RL_BUILD_DIR not set (ctest sets it)")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True, capture_output=True,
                   timeout=300)
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"
    assert (site / "rlhost" / "__init__.py").exists()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "RL_PLUGIN_PATH")}
    env["PYTHONPATH"] = str(site)
    script = ("import rlhost; print(rlhost.__file__); print(rlhost._core.search_path()); "
              "e = rlhost.make('FrozenLake-v1', is_slippery=False); e.reset(seed=0); print(e.step(2)[0])")
    out = subprocess.run([sys.executable, "-c", script], env=env, cwd=str(tmp_path), capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    file, path, state = out.stdout.splitlines()
    assert file.startswith(str(site))
    assert str(prefix / "lib" / "rlhost" / "plugins") in path
    assert state == "1"
