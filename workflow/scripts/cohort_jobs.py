"""Runs the wsistack-cli commands of one workflow job and records what each cost.

Every command's stdout and stderr go to the job's log; its wall seconds, exit status and peak RSS
(from wait4, the same rusage /usr/bin/time -v reports as 'Maximum resident set size') go to the
job's usage file (JSON), which the cohort report reads. A command that exits with a code the stage
does not accept raises StageFailed with the CLI's own error line, so Snakemake marks the job failed
(and runs it again next time) while the other stacks go on.
"""

import json
import os
import shlex
import subprocess
import time


class StageFailed(Exception):
    pass


def error_line(text):
    """The CLI's error message in a log: its last 'wsistack-cli:' line, else the last line."""
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    marked = [line for line in lines if line.startswith("wsistack-cli:") or line.startswith("error:")]
    return (marked or lines or [""])[-1]


class Job:
    """One workflow job: its log file, its usage file and the thread count its commands get."""

    def __init__(self, stage, log, usage, threads):
        self.stage, self.log, self.usage, self.threads = stage, log, usage, threads
        self.commands = []
        os.makedirs(os.path.dirname(log), exist_ok=True)
        open(log, "w").close()
        self._write_usage("running")

    def _write_usage(self, status, error=""):
        record = {"stage": self.stage, "status": status, "error": error, "commands": self.commands,
                  "seconds": sum(c["seconds"] for c in self.commands),
                  "peak_rss_kb": max((c["peak_rss_kb"] for c in self.commands), default=0)}
        tmp = self.usage + ".part"
        with open(tmp, "w") as f:
            json.dump(record, f, indent=1)
        os.replace(tmp, self.usage)

    def fail(self, message):
        """Records a failure that is not a command's (e.g. a bad sheet row) and raises it."""
        with open(self.log, "a") as f:
            f.write(f"error: {message}\n")
        self._write_usage("failed", message)
        raise StageFailed(f"{self.stage}: {message}")

    def run(self, cli, args, ok_codes=(0,)):
        """Runs cli with args; returns its stdout. OpenCV's pool gets this job's thread count."""
        env = dict(os.environ, OPENCV_FOR_THREADS_NUM=str(self.threads))
        with open(self.log, "a") as log:
            log.write("$ " + shlex.join([cli, *args]) + "\n")
        out_path = self.log + ".stdout"
        with open(out_path, "w") as out, open(self.log, "a") as err:
            start = time.monotonic()
            proc = subprocess.Popen([cli, *args], stdout=out, stderr=err, env=env, stdin=subprocess.DEVNULL)
            _, status, usage = os.wait4(proc.pid, 0)
            proc.returncode = os.waitstatus_to_exitcode(status)
            seconds = time.monotonic() - start
        with open(out_path) as f:
            stdout = f.read()
        os.remove(out_path)
        with open(self.log, "a") as log:
            log.write(stdout)
        code = proc.returncode
        self.commands.append({"command": args[0], "exit": code, "seconds": round(seconds, 3),
                              "peak_rss_kb": usage.ru_maxrss})
        if code not in ok_codes:
            with open(self.log) as f:
                message = error_line(f.read())
            why = f"killed by signal {-code}" if code < 0 else f"exit {code}"
            self._write_usage("failed", f"{args[0]} ({why}): {message}")
            raise StageFailed(f"{self.stage}: wsistack-cli {args[0]} ({why}): {message}")
        self._write_usage("running")
        return stdout

    def done(self):
        self._write_usage("ok")


def write_atomic(path, text):
    """Writes a job's declared output last and whole, so it exists only for a finished job."""
    tmp = path + ".part"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)
