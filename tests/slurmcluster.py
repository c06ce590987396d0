"""A real single-node SLURM for the job scripts' tests: Debian's munged, slurmctld and slurmd
started directly (no systemd, nothing installed in /etc) with a munge key, a slurm.conf, spool,
state and logs in one folder, on free ports; the node is this machine (`hostname -s`) with as
many CPUs as asked (the job scripts' 2 ranks on a 2-core machine). The daemons run niced, so
every job inherits it. `stop` cancels what is left and ends the three daemons."""
from __future__ import annotations

import os
import re
import shutil
import signal
import socket
import subprocess
import time
from pathlib import Path

DAEMONS = ("munged", "slurmctld", "slurmd", "sbatch", "scontrol")


def missing_programs() -> list[str]:
    """The programs of the packages (munge, slurmctld, slurmd, slurm-client) not installed."""
    return [p for p in DAEMONS
            if shutil.which(p) is None and not Path("/usr/sbin", p).exists()]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _program(name: str) -> str:
    return shutil.which(name) or str(Path("/usr/sbin", name))


class SlurmCluster:
    def __init__(self, root: Path, cpus: int = 2, niceness: int = 10):
        self.root = root
        self.cpus = cpus
        self.niceness = niceness
        self.node = socket.gethostname().split(".")[0]
        self.conf = root / "slurm.conf"
        self.procs: dict[str, subprocess.Popen] = {}

    # ------------------------------------------------------------------ set-up
    def _write_config(self) -> None:
        r = self.root
        for d in ("munge", "state", "spool", "log"):
            (r / d).mkdir(parents=True, exist_ok=True)
            os.chmod(r / d, 0o700)
        key = r / "munge/munge.key"
        key.write_bytes(os.urandom(1024))
        os.chmod(key, 0o400)
        ctld, slurmd = _free_port(), _free_port()
        self.conf.write_text(f"""\
ClusterName=cfddemtest
SlurmctldHost={self.node}(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={r}/munge/socket
SlurmctldPort={ctld}
SlurmdPort={slurmd}
StateSaveLocation={r}/state
SlurmdSpoolDir={r}/spool
SlurmctldPidFile={r}/slurmctld.pid
SlurmdPidFile={r}/slurmd.pid
SlurmctldLogFile={r}/log/slurmctld.log
SlurmdLogFile={r}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=pmix
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
SlurmdParameters=config_overrides
MailProg=/bin/true
ReturnToService=2
MinJobAge=3600
KillWait=15
NodeName={self.node} NodeAddr=127.0.0.1 CPUs={self.cpus} State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES
""")

    def env(self, base: dict[str, str] | None = None) -> dict[str, str]:
        """base (default: this process's) with SLURM_CONF pointing at this cluster."""
        env = dict(os.environ if base is None else base)
        env["SLURM_CONF"] = str(self.conf)
        for k in [k for k in env if k.startswith(("SLURM_", "SBATCH_", "SRUN_"))]:
            if k != "SLURM_CONF":
                del env[k]              # a test run inside a job must not leak its job
        return env

    def _niced(self) -> None:
        now = os.getpriority(os.PRIO_PROCESS, 0)
        if now < self.niceness:
            os.setpriority(os.PRIO_PROCESS, 0, self.niceness)

    def start(self, timeout: float = 30) -> float:
        """Start munged, slurmctld and slurmd; the seconds until the node is idle."""
        self._write_config()
        r = self.root
        t0 = time.monotonic()
        subprocess.run([_program("munged"), "-f", f"--key-file={r}/munge/munge.key",
                        f"--socket={r}/munge/socket", f"--pid-file={r}/munge/munged.pid",
                        f"--seed-file={r}/munge/seed", f"--log-file={r}/munge/munged.log"],
                       check=True, capture_output=True, preexec_fn=self._niced, timeout=30)
        env = self.env()
        for name, args in (("slurmctld", ["-D", "-i"]), ("slurmd", ["-D"])):
            out = open(r / "log" / f"{name}.out", "w")
            self.procs[name] = subprocess.Popen([_program(name), *args], env=env, stdout=out,
                                                stderr=subprocess.STDOUT,
                                                preexec_fn=self._niced,
                                                start_new_session=True)
        while time.monotonic() - t0 < timeout:
            for name, p in self.procs.items():
                if p.poll() is not None:
                    raise RuntimeError(f"{name} exited ({p.returncode}): "
                                       + (r / "log" / f"{name}.out").read_text()[-2000:])
            state = subprocess.run(["sinfo", "-h", "-o", "%T"], env=env, capture_output=True,
                                   text=True).stdout.strip()
            if state == "idle":
                return time.monotonic() - t0
            time.sleep(0.1)
        raise RuntimeError(f"the node is not up after {timeout} s (sinfo: {state!r}); "
                           f"logs in {r / 'log'}")

    # ------------------------------------------------------------------ jobs
    def sbatch(self, args: list[str], cwd: Path, env: dict[str, str]) -> int:
        out = subprocess.run(["sbatch", "--parsable", *args], cwd=cwd, env=self.env(env),
                             capture_output=True, text=True, timeout=60)
        if out.returncode != 0:
            raise AssertionError(f"sbatch {args} failed: {out.stderr}")
        return int(out.stdout.strip().split(";")[0])

    def job(self, job_id: int) -> dict[str, str]:
        """scontrol's record of a job (kept MinJobAge after it ended)."""
        out = subprocess.run(["scontrol", "show", "job", "-o", str(job_id)], env=self.env(),
                             capture_output=True, text=True, timeout=30).stdout
        return dict(re.findall(r"(\w[\w:/]*)=(\S*)", out))

    def scontrol(self, *args: str) -> None:
        """scontrol on this cluster (hold, release, update ...); a failure raises."""
        subprocess.run(["scontrol", "--quiet", *args], env=self.env(), check=True, timeout=30)

    def jobs(self) -> list[int]:
        out = subprocess.run(["squeue", "-h", "-o", "%A"], env=self.env(), capture_output=True,
                             text=True, timeout=30).stdout
        return [int(x) for x in out.split()]

    def wait(self, job_id: int, timeout: float) -> dict[str, str]:
        """Wait until the job has ended; its record. A timeout cancels it and fails."""
        t0 = time.monotonic()
        while True:
            rec = self.job(job_id)
            if rec.get("JobState") not in (None, "PENDING", "RUNNING", "CONFIGURING",
                                           "COMPLETING", "SUSPENDED"):
                return rec
            if time.monotonic() - t0 > timeout:
                subprocess.run(["scancel", str(job_id)], env=self.env(), timeout=30)
                raise AssertionError(f"job {job_id} still {rec.get('JobState')} after "
                                     f"{timeout} s: {rec.get('Reason')}")
            time.sleep(1)

    # ------------------------------------------------------------------ tear-down
    def stop(self, timeout: float = 30) -> float:
        """Cancel every job, end the daemons (the cluster's own processes only)."""
        t0 = time.monotonic()
        env = self.env()
        if "slurmctld" in self.procs and self.procs["slurmctld"].poll() is None:
            subprocess.run(["scancel", "--full", "--state=RUNNING"], env=env,
                           capture_output=True, timeout=30)
            subprocess.run(["scancel", "--state=PENDING"], env=env, capture_output=True,
                           timeout=30)
            while self.jobs() and time.monotonic() - t0 < timeout:
                time.sleep(0.5)
            subprocess.run(["scontrol", "shutdown"], env=env, capture_output=True, timeout=30)
        for p in self.procs.values():
            try:
                p.wait(timeout=max(1.0, timeout - (time.monotonic() - t0)))
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        pid = self.root / "munge/munged.pid"
        if pid.exists():
            try:
                os.kill(int(pid.read_text().split()[0]), signal.SIGTERM)
            except (ProcessLookupError, ValueError):
                pass
            while pid.exists() and time.monotonic() - t0 < timeout + 10:
                time.sleep(0.1)
        return time.monotonic() - t0
