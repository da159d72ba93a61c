"""Where a Python module installed under a prefix goes, for this interpreter.

Prints two words: the folder relative to the prefix, and 1 if this interpreter searches it
(0 if not). The folder is Debian's python3 folder under /usr (as Debian's python3-* packages
do), else the first of this interpreter's site folders (its user site included) that lies
under the prefix, else Debian's layout for /usr/local and the POSIX one elsewhere.

    python3 python_site_dir.py PREFIX
"""
import os
import site
import sys


def real(path):
    return os.path.realpath(os.path.expanduser(path))


def main():
    prefix = real(sys.argv[1])
    version = "python%d.%d" % sys.version_info[:2]
    site_dirs = site.getsitepackages() + [site.getusersitepackages()]
    if prefix == "/usr":
        relative = "lib/python3/dist-packages"
    else:
        under = [d for d in site_dirs if os.path.commonpath([real(d), prefix]) == prefix]
        if under:
            relative = os.path.relpath(real(under[0]), prefix)
        elif prefix == "/usr/local":
            relative = "lib/%s/dist-packages" % version
        else:
            relative = "lib/%s/site-packages" % version
    target = os.path.join(prefix, relative)
    searched = any(real(d) == target for d in site_dirs + sys.path if d)
    print(relative, 1 if searched else 0)


if __name__ == "__main__":
    main()
