# `cmake --install` puts the module where Debian's python3 finds it: under
# the prefix's platlib (lib/python3.X/dist-packages for /usr/local, which is
# on /usr/bin/python3's sys.path), importable from there alone.
import os
import re
import subprocess
import sys

BUILD = os.environ.get("BRISTLEBOT_BUILD_DIR", "")


def cache_value(name):
    with open(os.path.join(BUILD, "CMakeCache.txt")) as f:
        for line in f:
            m = re.match(rf"{name}:[A-Z]+=(.*)$", line.strip())
            if m:
                return m.group(1)
    raise AssertionError(f"{name} not in CMakeCache.txt")


def test_install_dir_is_on_debian_pythons_path():
    rel = cache_value("BRISTLEBOT_PYTHON_INSTALL_DIR")
    assert not os.path.isabs(rel)
    if cache_value("CMAKE_INSTALL_PREFIX") == "/usr/local" and sys.executable == "/usr/bin/python3":
        assert rel == f"lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages"
        assert os.path.join("/usr/local", rel) in sys.path


def test_installed_module_imports_and_derives(tmp_path):
    prefix = tmp_path / "prefix"
    p = subprocess.run(["cmake", "--install", BUILD, "--prefix", str(prefix)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    site = prefix / cache_value("BRISTLEBOT_PYTHON_INSTALL_DIR")
    assert (site / "bristlebot" / "__init__.py").is_file()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = ("import bristlebot, fractions; d = bristlebot.derive(order=2, at='xi=2,lambda=1/2,tan_alpha=3/4,c=1/3'); "
            "print(bristlebot.__file__); print(d.mean_velocity[2])")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=str(tmp_path))
    assert p.returncode == 0, p.stderr
    where, w_star = p.stdout.split()
    assert where.startswith(str(site))
    assert w_star == "-3/13"
