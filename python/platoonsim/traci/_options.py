"""SUMO's command line as traci.start takes it (``[binary, "-c", cfg, ...]``), read into the
options of platoonsim.Simulation (docs/python.md, "TraCI"). The binary is ignored. An option
that would change the results and is not supported raises; options that only change what
SUMO prints or how its GUI looks are accepted and have no effect."""
from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass, field
from typing import List, Optional
from xml.sax.saxutils import quoteattr

# options with no effect on the results here (SUMO's messages, GUI, server), with or without a value
_IGNORED_FLAGS = {"--no-step-log", "--no-warnings", "-W", "--quit-on-end", "-Q", "--start", "-S", "--verbose", "-v",
                  "--duration-log.statistics", "-t", "--duration-log.disable", "--no-duration-log",
                  "--xml-validation.net", "--print-options", "--statistic-output.disable"}
_IGNORED_VALUED = {"--log", "-l", "--message-log", "--error-log", "--gui-settings-file", "-g", "--window-size",
                   "--window-pos", "--delay", "-d", "--remote-port", "--num-clients", "--xml-validation", "-X",
                   "--step-log.period", "--threads"}
_ALIASES = {"-c": "--configuration-file", "-n": "--net-file", "-r": "--route-files", "-a": "--additional-files",
            "-b": "--begin", "-e": "--end", "--tripinfo": "--tripinfo-output"}
_VALUED = {"--configuration-file", "--net-file", "--route-files", "--additional-files", "--begin", "--end",
           "--step-length", "--seed", "--tripinfo-output", "--fcd-output", "--device.fcd.period"}


class UnsupportedOption(ValueError):
    pass


@dataclass
class SumoOptions:
    config: str = ""                  # a .sumocfg (written for -n/-r/-a without -c)
    end: Optional[float] = None
    step_length: Optional[float] = None
    seed: Optional[int] = None
    tripinfo: Optional[str] = None    # path the tripinfo output is copied to at close
    fcd: Optional[str] = None
    fcd_period: float = 1.0
    made_config: Optional[str] = None  # a configuration written here (removed at close)
    args: List[str] = field(default_factory=list)


def _number(option: str, text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise UnsupportedOption(f"{option} {text!r}: not a number") from None


def parse(cmd: List[str]) -> SumoOptions:
    if isinstance(cmd, str) or not cmd:
        raise UnsupportedOption("traci.start takes a list: [binary, '-c', 'scenario.sumocfg', ...]")
    o = SumoOptions(args=[str(a) for a in cmd])
    values = {}
    args = o.args[1:]
    k = 0
    while k < len(args):
        a = args[k]
        name, eq, inline = a.partition("=") if a.startswith("--") else (a, "", "")
        name = _ALIASES.get(name, name)
        if name in _IGNORED_FLAGS:
            if eq or (k + 1 < len(args) and args[k + 1].lower() in ("true", "false")):
                k += 0 if eq else 1
            k += 1
            continue
        takes = name in _VALUED or name in _IGNORED_VALUED
        if not takes:
            raise UnsupportedOption(f"SUMO option {a!r} is not supported by platoonsim.traci "
                                    "(docs/python.md lists the options it reads)")
        if eq:
            value = inline
        elif k + 1 < len(args):
            value = args[k + 1]
            k += 1
        else:
            raise UnsupportedOption(f"SUMO option {a!r} needs a value")
        k += 1
        if name in _IGNORED_VALUED:
            continue
        values[name] = value
    if "--begin" in values and _number("--begin", values["--begin"]) != 0.0:
        raise UnsupportedOption(f"--begin {values['--begin']}: platoonsim runs start at 0 s")
    if "--end" in values:
        o.end = _number("--end", values["--end"])
    if "--step-length" in values:
        o.step_length = _number("--step-length", values["--step-length"])
    if "--seed" in values:
        s = _number("--seed", values["--seed"])
        if s != int(s):
            raise UnsupportedOption(f"--seed {values['--seed']}: not a whole number")
        o.seed = int(s)
    o.tripinfo = values.get("--tripinfo-output")
    o.fcd = values.get("--fcd-output")
    if "--device.fcd.period" in values:
        o.fcd_period = _number("--device.fcd.period", values["--device.fcd.period"])
    files = [n for n in ("--net-file", "--route-files", "--additional-files") if n in values]
    if "--configuration-file" in values:
        if files:
            raise UnsupportedOption(f"{files[0]} together with a configuration file (-c) is not supported; "
                                    "name the files in the configuration")
        o.config = values["--configuration-file"]
    elif "--net-file" in values:
        o.made_config = _write_config(values)
        o.config = o.made_config
    else:
        raise UnsupportedOption("traci.start needs -c CONFIG.sumocfg, or -n NET with -r ROUTES")
    return o


def _write_config(values) -> str:
    """A configuration naming the -n/-r/-a files (absolute paths, as SUMO reads them from the
    working directory)."""
    def files(name):
        return ",".join(os.path.abspath(f) for f in values[name].split(",") if f)
    inputs = [f'        <net-file value={quoteattr(files("--net-file"))}/>']
    if "--route-files" in values:
        inputs.append(f'        <route-files value={quoteattr(files("--route-files"))}/>')
    if "--additional-files" in values:
        inputs.append(f'        <additional-files value={quoteattr(files("--additional-files"))}/>')
    fd, path = tempfile.mkstemp(prefix="platoonsim-traci-", suffix=".sumocfg")
    with os.fdopen(fd, "w") as f:
        f.write("<configuration>\n    <input>\n" + "\n".join(inputs) + "\n    </input>\n</configuration>\n")
    return path
