"""Private network namespaces for everything that opens an LCM multicast socket.

LCM's default transport is UDP multicast. Every episode, demo, test and benchmark runs in a
network namespace of its own with only a multicast-capable loopback, so no packet can leave
the host (docs/design.md, "Processes").
"""
import os
import shutil
import subprocess
import sys

ENV_FLAG = "SEAMLESS_PRIVATE_NETNS"

# Inside the new namespace: loopback up, multicast on it, and multicast routed to it.
_SETUP = ("ip link set lo up && ip link set lo multicast on && "
          "ip route add 224.0.0.0/4 dev lo && exec \"$@\"")


def inside():
    """True in a namespace that this module set up (inherited by child processes)."""
    return os.environ.get(ENV_FLAG) == "1"


def command(argv):
    """The argv that runs `argv` in a fresh private network namespace."""
    for tool in ("unshare", "ip"):
        if shutil.which(tool) is None:
            raise RuntimeError(f"`{tool}` not found: install util-linux and iproute2 (make deps)")
    # As root a plain network namespace; otherwise a user namespace maps us to root in it.
    flags = ["-n"] if os.geteuid() == 0 else ["-r", "-n"]
    return ["unshare", *flags, "--", "sh", "-c", _SETUP, "sh", *argv]


def run(argv, **kwargs):
    """Run `argv` in a private namespace; returns the CompletedProcess."""
    env = dict(kwargs.pop("env", None) or os.environ)
    env[ENV_FLAG] = "1"
    return subprocess.run(command(argv), env=env, **kwargs)


def reexec_inside(argv=None):
    """Re-run this Python program in a private namespace unless already in one.

    Returns None when already inside (the caller goes on), else the child's exit code.
    """
    if inside():
        return None
    argv = list(sys.argv if argv is None else argv)
    if argv[0].endswith("__main__.py"):      # started as `python -m seamless`
        argv[0:1] = ["-m", "seamless"]
    return run([sys.executable, *argv]).returncode


def main():
    """`python -m seamless.run.netns CMD ...`: run CMD in a private network namespace."""
    if len(sys.argv) < 2:
        print("usage: python -m seamless.run.netns CMD [ARGS...]", file=sys.stderr)
        return 2
    return run(sys.argv[1:]).returncode


if __name__ == "__main__":
    sys.exit(main())
