#!/usr/bin/python3
"""Approximate mass properties and aerodynamic coefficients of a notional 2,000-lb-class (MK-84-sized)
low-drag bomb, for the examples in this folder. NOT data of the real weapon: handbook-style estimates
(slender-body theory, Jorgensen's viscous crossflow, a component drag build-up with a generic transonic
drag rise), good to perhaps +-20 % on the static derivatives and +-50 % on damping. See README.md.

    /usr/bin/python3 estimate_store.py          # writes mk84_aero.csv, prints the deck values

Axes: x from the nose tip, aft; y up; z left (the body's grid axes, like the decks). Reference area
S = pi D^2 / 4, reference length L = D; coefficients in the aeroballistic form of docs/aero-table-format.md
(CN > 0 away from the cross-flow, Cm > 0 nose up), moments about the nominal CG of the assembled store.
"""

import math
import os

import numpy as np

# --- Geometry (m): notional, sized like a 2,000-lb-class low-drag bomb --------------------------------
LENGTH = 3.84  # overall, nose tip to fin trailing edge
D = 0.458  # body diameter
R = D / 2
NOSE = 1.25  # tangent-ogive nose length (fineness 2.7)
BOAT_TAIL = 2.60  # start of the conical boat tail
R_END = 0.105  # radius at the aft end
# Four fin panels in an X (45 deg roll): root on a mounting ring of radius R_FIN_ROOT, trapezoidal,
# trailing edges at the aft end.
R_FIN_ROOT = 0.15
S_FIN = 0.32  # fin semi-span from the axis (0.64 m tip to tip)
ROOT_LE, TIP_LE, TE = 3.05, 3.49, LENGTH
# --- Masses -------------------------------------------------------------------------------------------
MASS_TOTAL = 900.0  # kg
MASS_FIN = 6.0  # kg per panel (the folding-fin variant hinges them)
FIN_THICKNESS = 0.015  # m, mean
NOSE_DENSITY, TAIL_DENSITY = 1.5, 0.3  # relative to the cylindrical section (density_factor)
# Slender-body theory overpredicts the lift lost on a boat tail (the real flow separates there); handbook
# methods keep only part of it. Fraction kept:
BOAT_TAIL_LIFT_FRACTION = 0.5
# Drag allowance for suspension lugs, fuze, fin-root gaps, blunt trailing edges (bombs: 30-80 %).
EXCRESCENCE_DRAG = 0.5


def radius(x):
    """Body radius at station x (tangent ogive, cylinder, cone)."""
    x = np.asarray(x, dtype=float)
    rho = (R * R + NOSE * NOSE) / (2 * R)  # ogive radius
    nose = np.sqrt(np.maximum(rho * rho - (NOSE - x) ** 2, 0.0)) + R - rho
    cone = R + (R_END - R) * (x - BOAT_TAIL) / (LENGTH - BOAT_TAIL)
    return np.where(x < NOSE, nose, np.where(x < BOAT_TAIL, R, cone))


def fin_chord(y):
    """Chord of a fin panel at distance y from the axis (R_FIN_ROOT <= y <= S_FIN) and its leading edge."""
    f = (y - R_FIN_ROOT) / (S_FIN - R_FIN_ROOT)
    le = ROOT_LE + f * (TIP_LE - ROOT_LE)
    return TE - le, le


def density_factor(x):
    """Relative density of the main body along x: a thick-walled nose with the fuze well (heavier), the
    cylindrical case full of explosive, and a thin hollow tail cone carrying the fins (lighter)."""
    return np.where(x < NOSE, NOSE_DENSITY, np.where(x < BOAT_TAIL, 1.0, TAIL_DENSITY))


def body_mass_properties(mass):
    """CG station, roll and pitch inertia of the main body: a solid of revolution whose density varies
    along x only (density_factor)."""
    x = np.linspace(0.0, LENGTH, 20001)
    a = math.pi * radius(x) ** 2 * density_factor(x)
    vol = np.trapz(a, x)
    lin = mass * a / vol  # kg/m
    xcg = np.trapz(lin * x, x) / mass
    ixx = np.trapz(lin * radius(x) ** 2 / 2, x)  # discs
    iyy = np.trapz(lin * (radius(x) ** 2 / 4 + (x - xcg) ** 2), x)
    return xcg, ixx, iyy


def fin_samples(n=200):
    """Area-weighted points (x, y) of one flat panel in its own plane (y radial)."""
    ys = np.linspace(R_FIN_ROOT, S_FIN, n + 1)
    ys = 0.5 * (ys[1:] + ys[:-1])
    dy = (S_FIN - R_FIN_ROOT) / n
    pts, w = [], []
    for y in ys:
        c, le = fin_chord(y)
        xs = le + (np.arange(n) + 0.5) * c / n
        pts += [(xx, y) for xx in xs]
        w += [c / n * dy] * n
    return np.array(pts), np.array(w)


def fin_panel_properties():
    """CG (x, radial) of one panel, its area, and its inertia about its own CG in (axial, radial,
    normal-to-plane) axes, as a plate of MASS_FIN and thickness FIN_THICKNESS (the thickness keeps the
    normal moment strictly below the sum of the other two, which a rounded thin-plate tensor may not)."""
    p, w = fin_samples()
    area = w.sum()
    m = MASS_FIN * w / area
    cx, cr = (m[:, None] * p).sum(0) / MASS_FIN
    dx, dr = p[:, 0] - cx, p[:, 1] - cr
    thick = MASS_FIN * FIN_THICKNESS**2 / 12
    i_axial = (m * dr * dr).sum() + thick  # about the axial direction through the CG
    i_radial = (m * dx * dx).sum() + thick
    i_normal = i_axial + i_radial - 2 * thick
    i_ar = (m * dx * dr).sum()  # product, integral of x r dm
    return cx, cr, area, (i_axial, i_radial, i_normal, i_ar)


def fin_in_body_axes(roll_deg):
    """A panel at roll position roll_deg (0: up, +y; 90: left, +z): its CG and the inertia tensor about
    its CG in body axes, and the unit radial direction."""
    cx, cr, _, (i_a, i_r, i_n, i_ar) = fin_panel_properties()
    phi = math.radians(roll_deg)
    e_r = np.array([0.0, math.cos(phi), math.sin(phi)])
    e_n = np.array([0.0, -math.sin(phi), math.cos(phi)])
    e_x = np.array([1.0, 0.0, 0.0])
    basis = np.stack([e_x, e_r, e_n], axis=1)  # columns: panel axes in body axes
    local = np.array([[i_a, -i_ar, 0.0], [-i_ar, i_r, 0.0], [0.0, 0.0, i_n]])
    return np.array([cx, 0, 0]) + cr * e_r, basis @ local @ basis.T, e_r


def assembled_mass_properties():
    """Main body (uniform solid) plus four deployed panels: totals about the system CG."""
    m_body = MASS_TOTAL - 4 * MASS_FIN
    xb, ixx_b, iyy_b = body_mass_properties(m_body)
    parts = [(m_body, np.array([xb, 0.0, 0.0]), np.diag([ixx_b, iyy_b, iyy_b]))]
    for roll in (45, 135, 225, 315):
        cg, j, _ = fin_in_body_axes(roll)
        parts.append((MASS_FIN, cg, j))
    cg = sum(m * c for m, c, _ in parts) / MASS_TOTAL
    j = np.zeros((3, 3))
    for m, c, jj in parts:
        d = c - cg
        j += jj + m * (d @ d * np.eye(3) - np.outer(d, d))
    return cg, j, (m_body, xb, ixx_b, iyy_b)


# --- Aerodynamics -------------------------------------------------------------------------------------
S_REF = math.pi * D * D / 4


def apparent_area(x):
    """Slender-body apparent-mass area of the cross-section at x: pi r^2 for the body, pi (s^2 - r^2 +
    r^4 / s^2) where the fins (local semi-span s) are present."""
    r = radius(x)
    a = math.pi * r * r
    # Local fin semi-span: the leading edge is straight from (ROOT_LE, root) to (TIP_LE, tip).
    if x > ROOT_LE:
        s = min(S_FIN, R_FIN_ROOT + (S_FIN - R_FIN_ROOT) * (x - ROOT_LE) / (TIP_LE - ROOT_LE))
        rr = R_FIN_ROOT  # the panels sit on the mounting ring
        a = max(a, math.pi * (s * s - rr * rr + rr**4 / (s * s)))
    return a


def crossflow_cd(mach_c):
    """Cross-flow drag coefficient of a circular cylinder vs cross-flow Mach number (Jorgensen's curve,
    coarsely)."""
    return float(np.interp(mach_c, [0.0, 0.4, 0.8, 1.0, 1.5, 3.0], [1.2, 1.2, 1.5, 1.7, 1.5, 1.3]))


def axial_zero_lift(mach):
    """CA at zero angle: friction + base + fins + excrescences at subsonic speed, times a generic
    low-drag-bomb transonic drag-rise factor."""
    re = 200.0 * LENGTH / 2.5e-5  # about 3e7 at 20,000 ft
    cf = 0.455 / math.log10(re) ** 2.58  # turbulent flat plate (Prandtl-Schlichting)
    x = np.linspace(0.0, LENGTH, 4001)
    wetted = np.trapz(2 * math.pi * radius(x), x)
    fineness = LENGTH / D
    ca_body = cf * (1 + 60 / fineness**3 + 0.0025 * fineness) * wetted / S_REF
    _, _, fin_area, _ = fin_panel_properties()
    tc = 0.05
    ca_fins = 4 * 2 * fin_area * cf * (1 + 2 * tc + 60 * tc**4) / S_REF
    a_base = math.pi * R_END**2
    ca_base = 0.029 / math.sqrt(ca_body * S_REF / a_base) * a_base / S_REF  # Hoerner
    subsonic = (1 + EXCRESCENCE_DRAG) * (ca_body + ca_fins + ca_base)
    rise = np.interp(mach, [0.0, 0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.5, 2.0],
                     [1.0, 1.0, 1.03, 1.12, 1.45, 1.95, 2.25, 2.35, 2.3, 2.0, 1.75])
    return subsonic * rise


def static_coefficients(mach, alpha, x_ref):
    """CA, CN, Cm about x_ref at total angle of attack alpha (rad)."""
    x = np.linspace(0.0, LENGTH, 4001)
    a_app = np.array([apparent_area(xx) for xx in x])
    # Potential (slender-body) part, Jorgensen's large-angle form sin(2a) cos(a/2) / 2 -> a.
    f_pot = math.sin(2 * alpha) * math.cos(alpha / 2) / 2
    dcn = 2 * np.gradient(a_app, x) / S_REF  # per rad, per m
    dcn = np.where((x > BOAT_TAIL) & (dcn < 0), BOAT_TAIL_LIFT_FRACTION * dcn, dcn)
    cn_pot = np.trapz(dcn, x) * f_pot
    cm_pot = -np.trapz(dcn * (x - x_ref), x) / D * f_pot
    # Viscous cross-flow on the body planform (eta ~ 0.65 for fineness ~8).
    planform = np.trapz(2 * radius(x), x)
    x_p = np.trapz(2 * radius(x) * x, x) / planform
    eta = 0.65
    cn_visc = eta * crossflow_cd(mach * math.sin(alpha)) * planform / S_REF * math.sin(alpha) ** 2
    cm_visc = -cn_visc * (x_p - x_ref) / D
    ca = axial_zero_lift(mach) * math.cos(alpha) ** 2
    return ca, cn_pot + cn_visc, cm_pot + cm_visc


def damping(x_ref):
    """Clp and Cmq (= Cnr) per rad of p D/(2V), q D/(2V): the fins' normal force at their arm (pitch)
    and radius (roll), strip theory, plus 10 % for the body."""
    a_tail = apparent_area(TE - 1e-9) - math.pi * R_FIN_ROOT**2
    cna_fins = 2 * a_tail / S_REF  # pitch-plane fin normal-force slope, per rad
    p, w = fin_samples()
    area = w.sum()
    x_cp = (w * p[:, 0]).sum() / area  # area centroid as the panel CP (slender wing: near it)
    arm = x_cp - x_ref
    cmq = -1.10 * 2 * cna_fins * (arm / D) ** 2
    a_panel = cna_fins * S_REF / (2 * area)  # per rad per unit panel area: two panels carry cna_fins
    i2 = (w * p[:, 1] ** 2).sum()
    clp = -8 * a_panel * i2 / (S_REF * D * D)
    return clp, cmq, cna_fins, arm


MACHS = [0.3, 0.6, 0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.5]
ALPHAS_DEG = [0, 2, 4, 6, 8, 10, 15, 20, 30, 45, 60, 90]


def main():
    cg, j, (m_body, xb, ixx_b, iyy_b) = assembled_mass_properties()
    x_ref = cg[0]
    clp, cmq, cna_fins, arm = damping(x_ref)
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mk84_aero.csv")
    with open(out, "w") as f:
        f.write("# Notional 2,000-lb-class (MK-84-sized) low-drag bomb: APPROXIMATE coefficients from\n"
                "# estimate_store.py (slender-body theory, viscous cross-flow, drag build-up; README.md).\n"
                "# NOT data of the real weapon. S = pi D^2/4 = %.5f m^2, L = D = %.3f m,\n"
                "# moments about x = %.4f m from the nose tip (the assembled store's CG).\n" % (S_REF, D, x_ref))
        f.write("mach, alpha_deg, CA, CN, Cm, Clp, Cmq, Cnr\n")
        for m in MACHS:
            for a in ALPHAS_DEG:
                ca, cn, cm = static_coefficients(m, math.radians(a), x_ref)
                ca, cn, cm = (round(v, 4) + 0.0 for v in (ca, cn, cm))  # + 0.0: no "-0.0000"
                f.write(f"{m:.2f}, {a:g}, {ca:.4f}, {cn:.4f}, {cm:.4f}, {clp:.3f}, {cmq:.2f}, {cmq:.2f}\n")
            f.write("\n")
    ca, cn, cm = static_coefficients(0.8, math.radians(2), x_ref)
    cna, cma = cn / math.radians(2), cm / math.radians(2)
    print(f"wrote {out}")
    print(f"assembled store: mass {MASS_TOTAL} kg, CG x = {cg[0]:.4f} m from the nose")
    print(f"  inertia about the CG, body axes (kg m^2):\n{np.array2string(j, precision=3)}")
    print(f"  main body alone: mass {m_body} kg, CG x = {xb:.4f} m, Ixx {ixx_b:.3f}, Iyy = Izz {iyy_b:.3f}")
    print(f"  fin hinge points (root line, radius {R_FIN_ROOT} m) at x = {fin_panel_properties()[0]:.4f} m")
    for roll in (45, 135, 225, 315):
        c, jf, e_r = fin_in_body_axes(roll)
        print(f"  fin at roll {roll}: cg {np.array2string(c, precision=4)}, radial {np.array2string(e_r, precision=4)}")
        print(f"    inertia about its CG: Ixx {jf[0,0]:.6g} Iyy {jf[1,1]:.6g} Izz {jf[2,2]:.6g} "
              f"Ixy {-jf[0,1]:.6g} Ixz {-jf[0,2]:.6g} Iyz {-jf[1,2]:.6g}")
    print(f"Mach 0.8: CA0 {ca:.4f}, CN_alpha {cna:.3f}/rad, Cm_alpha {cma:.3f}/rad, "
          f"static margin {-cma / cna:.2f} calibres")
    print(f"damping: Clp {clp:.3f}, Cmq = Cnr {cmq:.2f} (fin CN_alpha {cna_fins:.3f}/rad at arm {arm:.3f} m)")


if __name__ == "__main__":
    main()
