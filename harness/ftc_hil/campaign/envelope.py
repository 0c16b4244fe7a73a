"""Tolerance envelopes: bisection along rays of the (loss of effectiveness, bias) plane.

One search per envelope, surface, fault type, controller and ray. The plane is normalised to
the unit square (loss / max_loss, |bias| / max_bias_deg); ray r of R leaves the origin at angle
90 deg * r / (R - 1) (ray 0: loss alone, the last: bias alone) and ends on the square's edge, so
the rays cover the whole rectangle. A point s in [0, 1] along a ray is one run with a single
fault at time_s. Two boundaries are searched on the same runs: the largest s whose run passes
(the bounds hold, and everything else), and the largest s it survives (no crash, stall, dive,
divergence: store.SURVIVAL_CRITERIA). Bisection takes each as monotone along the ray; a run
that contradicts it is counted (non_monotone) and shown, never hidden.
A fault type without a size (stuck, off) is one run per surface and controller.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from ftc_hil.campaign.spec import Campaign, Envelope

DIGITS = 6      # fault sizes are rounded so their --set text is short and exact


@dataclass
class Boundary:
    """Largest s known to pass (lo) and smallest s known to fail (hi) along one ray."""
    lo: float | None = None
    hi: float | None = None

    def update(self, s: float, ok: bool) -> None:
        if ok:
            self.lo = s if self.lo is None else max(self.lo, s)
        else:
            self.hi = s if self.hi is None else min(self.hi, s)

    def done(self, tolerance: float) -> bool:
        if self.lo is None or self.hi is None:
            return self.lo == 1.0 or self.hi == 0.0
        return self.hi - self.lo <= tolerance + 1e-12

    def next_point(self, tolerance: float) -> float | None:
        if self.done(tolerance) or self.lo is None or self.hi is None:
            return None
        return round((self.lo + self.hi) / 2.0, 9)

    @property
    def value(self) -> float:
        """The boundary as far as it is known: the largest s that passed (0 if none did)."""
        return self.lo if self.lo is not None else 0.0


@dataclass(frozen=True)
class SearchId:
    envelope: int
    surface: str
    fault_type: str
    controller: str
    ray: int

    @property
    def label(self) -> str:
        return f"{self.envelope}/{self.surface}/{self.fault_type}"


@dataclass
class RaySearch:
    sid: SearchId
    spec: Envelope
    results: dict[float, tuple[bool, bool] | None] = field(default_factory=dict)   # s -> (passed, survived)
    hold: Boundary = field(default_factory=Boundary)
    survive: Boundary = field(default_factory=Boundary)
    not_run: int = 0

    @property
    def sized(self) -> bool:
        return self.sid.fault_type == "wrong"

    @property
    def tolerance(self) -> float:
        return 2.0 ** -self.spec.iterations

    @property
    def angle_rad(self) -> float:
        return 0.5 * math.pi * self.sid.ray / (self.spec.rays - 1) if self.sized else 0.0

    def unit_point(self, s: float) -> tuple[float, float]:
        """(loss / max_loss, |bias| / max_bias) of point s: the ray ends on the unit square's edge."""
        c, n = math.cos(self.angle_rad), math.sin(self.angle_rad)
        m = max(c, n)
        return s * c / m, s * n / m

    def fault(self, s: float) -> tuple[dict[str, Any], float | None, float | None]:
        """The single fault of point s, its effectiveness and bias (None for stuck / off)."""
        f: dict[str, Any] = {"time_s": self.spec.time_s, "surface": self.sid.surface, "type": self.sid.fault_type}
        if not self.sized:
            return f, None, None
        loss_u, bias_u = self.unit_point(s)
        eff = round(1.0 - loss_u * self.spec.max_loss, DIGITS)
        bias = round(self.spec.bias_sign * bias_u * self.spec.max_bias_deg, DIGITS) + 0.0   # no -0.0
        f["effectiveness"], f["bias_deg"] = eff, bias
        return f, eff, bias

    @property
    def stopped(self) -> bool:
        """A run of this ray was not carried out: the search ends where it is."""
        return self.not_run > 0

    def wanted(self) -> set[float]:
        """Points the search needs next (some may be in flight already)."""
        if self.stopped:
            return set()
        if not self.sized:
            return set() if 1.0 in self.results else {1.0}
        ends = {s for s in (0.0, 1.0) if s not in self.results}
        if ends:
            return ends
        out = set()
        for b in (self.hold, self.survive):
            s = b.next_point(self.tolerance)
            if s is not None and s not in self.results:
                out.add(s)
        return out

    @property
    def finished(self) -> bool:
        return not self.wanted()

    def record(self, s: float, passed: bool | None, survived: bool | None) -> None:
        if passed is None or survived is None:
            self.results[s] = None
            self.not_run += 1
            return
        self.results[s] = (passed, survived)
        self.hold.update(s, passed)
        self.survive.update(s, survived)

    def remaining_bound(self) -> int:
        """At most this many more runs (for the progress bar's total)."""
        if self.finished:
            return 0
        if not self.sized:
            return 1
        ends = sum(s not in self.results for s in (0.0, 1.0))
        steps = 0
        for b in (self.hold, self.survive):
            if b.lo is not None and b.hi is not None and not b.done(self.tolerance):
                steps += max(0, math.ceil(math.log2(max((b.hi - b.lo) / self.tolerance, 1.0))))
            elif b.lo is None or b.hi is None:
                steps += self.spec.iterations
        return ends + steps

    def non_monotone(self, survive: bool) -> int:
        """Runs that contradict the boundary found (a pass above it or a failure below it)."""
        b = self.survive if survive else self.hold
        bad = 0
        for s, r in self.results.items():
            if r is None:
                continue
            ok = r[1] if survive else r[0]
            if (ok and b.hi is not None and s > b.hi) or (not ok and b.lo is not None and s < b.lo):
                bad += 1
        return bad


def searches(campaign: Campaign) -> list[RaySearch]:
    out = []
    for i, env in enumerate(campaign.envelopes):
        for surface in env.surfaces:
            for fault_type in env.types:
                rays = env.rays if fault_type == "wrong" else 1
                for controller in campaign.controllers:
                    out += [RaySearch(SearchId(i, surface, fault_type, controller, r), env) for r in range(rays)]
    return out


def polygon(rays: list[RaySearch], survive: bool) -> list[tuple[float, float]]:
    """The region's outline in the unit square: origin, each ray's boundary point, origin."""
    pts = [(0.0, 0.0)]
    for r in sorted(rays, key=lambda r: r.sid.ray):
        pts.append(r.unit_point((r.survive if survive else r.hold).value))
    return pts


def area_share(rays: list[RaySearch], survive: bool) -> float:
    """Share of the unit square inside the region (shoelace over the fan of rays)."""
    pts = polygon(rays, survive)
    a = 0.0
    for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1], strict=True):
        a += x0 * y1 - x1 * y0
    return abs(a) / 2.0
