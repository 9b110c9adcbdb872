#!/usr/bin/env python3
"""The FlexTune API from Python with the standard library only (urllib):
run a preset, sweep a model error with several simulations, export a
comparison. Usage:

    FLEXTUNE_URL=http://127.0.0.1:8080/api/v1 python3 api/examples/flextune_client.py [OUT_DIR]
"""
import json
import os
import sys
import urllib.error
import urllib.request

API = os.environ.get("FLEXTUNE_URL", "http://127.0.0.1:8080/api/v1")


class ApiError(Exception):
    """An error answer: the problem+json's detail and its field/value/limit issues."""

    def __init__(self, status, problem):
        issues = "; ".join(f"{e['field']} = {e['value']}: {e['limit']}" for e in problem.get("errors", []))
        super().__init__(f"HTTP {status}: {problem.get('detail', '')}" + (f" ({issues})" if issues else ""))
        self.status = status
        self.problem = problem


def call(method, path, body=None, accept="application/json"):
    """Sends one request; returns the parsed JSON (or the text for other types)."""
    data = None if body is None else json.dumps(body).encode()
    request = urllib.request.Request(API + path, data=data, method=method, headers={"Accept": accept})
    if data is not None:
        request.add_header("Content-Type", "application/json")
    try:
        with urllib.request.urlopen(request, timeout=60) as response:
            text = response.read().decode()
            return json.loads(text) if response.headers.get_content_type() == "application/json" else text
    except urllib.error.HTTPError as error:
        raise ApiError(error.code, json.loads(error.read().decode() or "{}")) from None


def run_preset(name):
    scenario = call("GET", f"/presets/{name}")
    result = call("POST", "/simulations?points=0", scenario)
    print(f"{name}: move of {result['move_duration_s']:.4f} s")
    for law in result["laws"]:
        m = law["metrics"]
        print(f"  {law['label']:<12} {law['status']:<8} max|ex| {m['max_abs_ex_m'] * 1e3:.4g} mm")
    return scenario


def sweep_inertia_error(scenario, errors_percent):
    """One POST /simulations per value: MBC with a wrong inertia in its model."""
    print("MBC against its inertia model error:")
    for error in errors_percent:
        s = dict(scenario, laws=[law for law in scenario["laws"] if law["law"] == "mbc"],
                 model_error_percent={"inertia": error})
        metrics = call("POST", "/simulations?points=0", s)["laws"][0]["metrics"]
        print(f"  {error:+6.1f} %  max|ex| {metrics['max_abs_ex_m'] * 1e3:.4g} mm")


def export_comparison(out_dir):
    request = {"scenarios": ["paper-table4", "mbc-damping-error"]}
    os.makedirs(out_dir, exist_ok=True)
    csv = call("POST", "/comparisons?format=csv", request)
    with open(os.path.join(out_dir, "comparison.csv"), "w", encoding="utf-8") as f:
        f.write(csv)
    bundle = call("POST", "/comparisons?format=bundle&points=200", request)
    with open(os.path.join(out_dir, "flextune-comparison.json"), "w", encoding="utf-8") as f:
        json.dump(bundle, f)
    print(f"comparison of {len(bundle['scenarios'])} scenarios, {len(bundle['table'])} rows, written to {out_dir}")


def show_a_validation_error():
    try:
        call("POST", "/simulations", {"robot": "scara-s600", "duration_s": 100})
    except ApiError as error:
        print(f"as expected, {error}")
    else:
        raise SystemExit("an invalid scenario was accepted")


if __name__ == "__main__":
    paper = run_preset("paper-table4")
    sweep_inertia_error(paper, [-10.0, 0.0, 10.0])
    export_comparison(sys.argv[1] if len(sys.argv) > 1 else ".")
    show_a_validation_error()
