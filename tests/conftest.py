"""Shared fixtures: the paper vehicle, model variants, and a thin driver for the RK4 kernel."""

import os
import shutil

import numpy as np
import pytest

from auvguide.core.dynamics.model import make_model
from auvguide.core.open_loop import run_open_loop
from auvguide.core.workspace import make_workspace
from auvguide.vehicles import load_vehicle


@pytest.fixture(scope="session")
def paper():
    return load_vehicle("paper")


@pytest.fixture(scope="session")
def paper_model(paper):
    return paper.model()


def model_variant(model, **changes):
    """A copy of a VehicleModel with some parts replaced (M and M^-1 rebuilt)."""
    parts = dict(
        M_RB=model.M_RB,
        M_A=model.M_A,
        D_lin=model.D_lin,
        D_quad=model.D_quad,
        W=model.W,
        B=model.B,
        r_g=model.r_g,
        r_b=model.r_b,
    )
    parts.update(changes)
    return make_model(**parts)


def run_kernel(model, x0, tau, dt, n_steps, record_every=1, v_c_n=(0.0, 0.0, 0.0)):
    """run_open_loop with arrays allocated here. tau: 6 constant values or (n, 3, 6) stages.

    Returns (status, steps_done, t, x) with only the recorded rows.
    """
    tau = np.asarray(tau, dtype=float)
    if tau.shape == (6,):
        tau = np.broadcast_to(tau, (1, 3, 6)).copy()
    n_rec = n_steps // record_every + 2  # every k-th state and the last
    t = np.empty(n_rec)
    x = np.empty((n_rec, 12))
    status, steps, n = run_open_loop(
        model,
        np.asarray(x0, dtype=float),
        tau,
        np.asarray(v_c_n, dtype=float),
        float(dt),
        int(n_steps),
        int(record_every),
        t,
        x,
        make_workspace(),
    )
    return int(status), int(steps), t[:n], x[:n]


def tau_stages(tau_fn, n_steps, dt):
    """(n_steps, 3, 6): tau_fn at t, t + dt/2, t + dt of every step."""
    t = np.arange(n_steps) * dt
    out = np.empty((n_steps, 3, 6))
    for s, off in enumerate((0.0, 0.5 * dt, dt)):
        out[:, s, :] = np.array([tau_fn(ti + off) for ti in t])
    return out


@pytest.fixture(scope="session")
def kernel():
    return run_kernel


@pytest.fixture(scope="session")
def variant():
    return model_variant


@pytest.fixture(scope="session")
def stages():
    return tau_stages


def full_rate(name):
    """A built-in mission recording every step (the built-ins record every 10th)."""
    from auvguide.batch import variant

    return variant(name, {"simulation.record_every": 1})


def pytest_collection_modifyitems(items):
    """Tests that drive the headless browser are marked ``browser`` (by their fixture)."""
    for item in items:
        if "browser" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.browser)


@pytest.fixture(scope="session")
def browser():
    """One headless Chromium for the session, with no network. Where chromium, chromedriver or
    selenium are missing the browser tests are skipped, except in CI (CI=true): a failure."""
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver_path = shutil.which("chromedriver")
    missing = [name for name, found in (("chromium", chromium), ("chromedriver", driver_path)) if not found]
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        missing.append("selenium")
    if missing:
        if os.environ.get("CI"):
            pytest.fail(f"CI must have {', '.join(missing)} (see .ci/run)")
        pytest.skip(f"no {', '.join(missing)}")
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for arg in (
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--window-size=1300,1000",
        "--enable-unsafe-swiftshader",
        "--use-angle=swiftshader",
        # no network: every host name fails to resolve, and any proxy use goes nowhere
        "--host-resolver-rules=MAP * ~NOTFOUND",
        "--proxy-server=http://127.0.0.1:9",
        "--proxy-bypass-list=<-loopback>",
    ):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    driver = webdriver.Chrome(service=Service(driver_path), options=options)
    yield driver
    driver.quit()
