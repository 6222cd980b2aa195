"""Make the secret files docker/compose.yaml reads (docker/secrets/, which git and the image ignore).

    python scripts/make_secrets.py [--dir docker/secrets] [--router-name HOST ...] [--force]

What it writes, each read by whom:

    api_keys            HTTP key lines (sha256 hashes) of the replicas: one `tests` key, scopes `*`
    tests_api_key       the plain `tests` key (the `tests` profile sends it)
    zenoh_ca.pem        the CA certificate that the replicas, the tests and robots verify the router with
    zenoh_router.pem    the router's TLS certificate (subjectAltName zenoh-router, localhost, 127.0.0.1
                        and every --router-name: the names robots dial) and its private key,
    zenoh_router.key    read by the router only
    zenoh_credentials   the router's usrpwd dictionary, `user:password` lines (zenoh keeps them in clear)
    zenoh.env           GMMGRASP_ZENOH_PASSWORD of user `gmmgrasp` (the replicas' env_file)
    zenoh_tests.env     GMMGRASP_ZENOH_PASSWORD of user `gmmgrasp-tests` (the tests' env_file)
    panda-agent.password the password of user `panda-agent`, for the robot's agent

Certificates come from the `openssl` command (valid 825 days, EC P-256); keys and passwords from
`secrets`. Existing files are kept unless --force, so re-running does not rotate anything.
"""

from __future__ import annotations

import argparse
import secrets
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from gmmgrasp.api.auth import key_line, new_token

ROOT = Path(__file__).resolve().parents[1]
ZENOH_USERS = ("gmmgrasp", "gmmgrasp-tests", "panda-agent")  # the subjects of zenoh-router.secure.json5
CERT_DAYS = 825


def _openssl(*args: str) -> None:
    subprocess.run(["openssl", *args], check=True, capture_output=True, timeout=60)


def make_tls(out: Path, names: list[str]) -> None:
    """A CA, and a router certificate it signs for ``names`` (DNS names or IPv4 addresses)."""
    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        _openssl("ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", str(t / "ca.key"))
        _openssl(
            "req", "-x509", "-new", "-key", str(t / "ca.key"), "-sha256", "-days", str(CERT_DAYS),
            "-subj", "/CN=gmmgrasp zenoh CA", "-out", str(out / "zenoh_ca.pem"),
        )  # fmt: skip
        _openssl("ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", str(t / "router.ec"))
        _openssl(
            "pkcs8", "-topk8", "-nocrypt", "-in", str(t / "router.ec"), "-out", str(out / "zenoh_router.key")
        )
        alt = ",".join(
            f"IP:{n}" if n.replace(".", "").isdigit() else f"DNS:{n}" for n in dict.fromkeys(names)
        )
        (t / "ext.cnf").write_text(
            f"subjectAltName={alt}\nbasicConstraints=critical,CA:FALSE\nextendedKeyUsage=serverAuth\n"
        )
        _openssl(
            "req", "-new", "-key", str(out / "zenoh_router.key"), "-subj", "/CN=zenoh-router",
            "-out", str(t / "router.csr"),
        )  # fmt: skip
        _openssl(
            "x509", "-req", "-in", str(t / "router.csr"), "-CA", str(out / "zenoh_ca.pem"),
            "-CAkey", str(t / "ca.key"), "-set_serial", str(secrets.randbits(63)),
            "-days", str(CERT_DAYS), "-sha256",
            "-extfile", str(t / "ext.cnf"), "-out", str(out / "zenoh_router.pem"),
        )  # fmt: skip
    (out / "zenoh_router.key").chmod(0o600)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", type=Path, default=ROOT / "docker" / "secrets")
    parser.add_argument("--router-name", action="append", default=[], help="a name robots dial the router by")
    parser.add_argument("--force", action="store_true", help="replace existing files")
    args = parser.parse_args(argv)
    if shutil.which("openssl") is None:
        parser.error("the openssl command is needed for the router's certificate")
    out: Path = args.dir
    out.mkdir(parents=True, exist_ok=True)
    made = []
    if args.force or not (out / "api_keys").exists() or not (out / "tests_api_key").exists():
        token = new_token()
        (out / "api_keys").write_text(f"# made by scripts/make_secrets.py\n{key_line('tests', '*', token)}\n")
        (out / "tests_api_key").write_text(token + "\n")
        made += ["api_keys", "tests_api_key"]
    if args.force or not all(
        (out / f).exists() for f in ("zenoh_ca.pem", "zenoh_router.pem", "zenoh_router.key")
    ):
        make_tls(out, ["zenoh-router", "localhost", "127.0.0.1", *args.router_name])
        made += ["zenoh_ca.pem", "zenoh_router.pem", "zenoh_router.key"]
    if args.force or not (out / "zenoh_credentials").exists():
        passwords = {user: secrets.token_urlsafe(24) for user in ZENOH_USERS}
        (out / "zenoh_credentials").write_text("".join(f"{u}:{p}\n" for u, p in passwords.items()))
        (out / "zenoh.env").write_text(f"GMMGRASP_ZENOH_PASSWORD={passwords['gmmgrasp']}\n")
        (out / "zenoh_tests.env").write_text(f"GMMGRASP_ZENOH_PASSWORD={passwords['gmmgrasp-tests']}\n")
        (out / "panda-agent.password").write_text(passwords["panda-agent"] + "\n")
        for name in ("zenoh_credentials", "panda-agent.password"):
            (out / name).chmod(0o600)
        made += ["zenoh_credentials", "zenoh.env", "zenoh_tests.env", "panda-agent.password"]
    # The replicas run as uid 10001 and read their secrets through read-only bind mounts: the public
    # CA, the key hashes and the env files must be readable; the router's key and dictionary are not.
    for name in (
        "api_keys",
        "tests_api_key",
        "zenoh_ca.pem",
        "zenoh_router.pem",
        "zenoh.env",
        "zenoh_tests.env",
    ):
        (out / name).chmod(0o644)
    print(f"{out}: made {', '.join(made) if made else 'nothing (all present; --force replaces)'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
