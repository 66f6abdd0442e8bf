# NREL Gearbox Reliability Collaborative (GRC) 750 kW gearbox, lumped helical model (36 DOF).
#
# Tooth data are the public GRC geometry (Oyague, "Gearbox Reliability Collaborative (GRC)
# description and loading", NREL/TP-5000-47773, as tabulated in gfsReboucas/Drivetrain and
# /work/shared/data/public-gearboxes.json). Everything else is chosen and tagged on its line:
#   [public]   public GRC geometry / rating
#   [derived]  left out on purpose: HyGear derives it from the tooth data (`hygear check`, *)
#   [scaled]   scaled from the 5 MW GRC-derived set (Dabrowski & Natarajan, as tabulated in
#              IdahoLabResearch/Type_5_Wind_Turbine_Drivetrain) or from the NREL 5 MW bearing
#              table (Nejad et al. 2016, doi 10.1002/we.1884) by the factor written next to it
#   [assumed]  engineering choice, reason on the line
# [scaled] uses the similarity laws with the torque ratio to the 5 MW reference,
# T_GRC / T_5MW = 324.07 kN m / 3946 kN m (5 MW at 12.1 rpm) = 0.08213: masses x 0.08213,
# inertias x 0.08213^(5/3) = 0.01550, stiffnesses x 0.08213^(1/3) = 0.4347.
# Steel 7850 kg/m^3 for the blanks (HyGear default). All values SI.
name: grc-750kw
description: >-
  NREL GRC 750 kW wind-turbine gearbox (3-planet helical planetary, floating sun on a sun
  shaft to the low-speed-shaft gear, two helical parallel stages), public tooth geometry,
  blank masses/inertias and ISO 6336-1 mesh stiffnesses derived by HyGear, other values
  assumed or scaled (see README.md).

model:
  dof_set: helical                # [public] the seed paper's x, y, z, rotation per body (36 DOF)

bodies:
  - name: carrier
    mass: 1176                    # [scaled] 5 MW GRC-scaled carrier 14315 kg x 0.08213 (a rough
                                  #   two-cheek carrier with pins gives ~1.1 t, see README)
    inertia: 115.5                # [scaled] 7452 kg m^2 x 0.01550 (rough estimate ~120 kg m^2)
  - name: ring
    fixed: true                   # [public] ring fixed to the housing (torque arm), rigid
  - name: sun
    bore_diameter: 0.0            # [assumed] sun pinion integral with the solid sun shaft;
                                  #   mass, inertia [derived] (solid blank to the pitch circle)
  - name: h1                      # 82-tooth intermediate wheel on the low-speed shaft (LSS)
    bore_diameter: 0.25           # [assumed] seat on the hollow LSS; mass, inertia [derived]
  - name: h2                      # 23-tooth intermediate pinion (middle shaft)
    bore_diameter: 0.0            # [assumed] pinion integral with the shaft; [derived]
  - name: h3                      # 88-tooth high-speed wheel (middle shaft)
    bore_diameter: 0.15           # [assumed] seat on the intermediate shaft; [derived]
  - name: h4                      # 22-tooth high-speed pinion (HSS, to the generator)
    bore_diameter: 0.0            # [assumed] pinion integral with the HSS; [derived]

planetary_stages:
  - name: ps
    sun: sun
    ring: ring
    carrier: carrier
    teeth: {sun: 21, planet: 39, ring: 99}   # [public]
    normal_module: 0.010                     # [public] 10 mm
    normal_pressure_angle_deg: 20            # [public]
    helix_angle_deg: 7.5                     # [public]
    face_width: 0.2275                       # [public, unverified] 227.5 mm
    sun_hand: left                           # [assumed] hand not in our public data
    # planet-centre radius, base radii, contact ratios, k_sp, k_rp: [derived] (ISO 6336-1)
    planets:
      count: 3                               # [public], equally spaced (120 deg, assemblable)
      bore_diameter: 0.30                    # [assumed] planet-bearing seat, rim 3.5 m_n below
                                             #   the root circle; mass, inertia [derived]
      position_errors:                       # [assumed] pin position error, planet 1 only
        - {tangential: 50.0e-6}              #   50 um tangential (typical pin-hole tolerance)
        - {}
        - {}
    sun_planet:
      damping_ratio: 0.05                    # [assumed] mesh damping ratio 5 %
      stiffness_variation: {type: contact-ratio}  # [derived] contact-line length
      error_amplitude: 5.0e-6                # [assumed] transmission error e_a, 5 um
    ring_planet:
      damping_ratio: 0.05                    # [assumed]
      stiffness_variation: {type: contact-ratio}  # [derived]
      error_amplitude: 5.0e-6                # [assumed]
    planet_bearing:
      radial: 2.61e9                         # [scaled] 5 MW set 2 x 3e9 N/m x 0.4347
      axial: 1.0e8                           # [assumed] CRBs carry no thrust (Nejad PL 9.1e4);
                                             #   planets located by the carrier cheeks
      damping: {radial: 2.0e4, axial: 3.8e3}  # [assumed] 2 % of critical: 2 (0.02) sqrt(k m_planet)

meshes:
  - name: h1-h2                              # intermediate stage, LSS wheel -> middle pinion
    gears: [h1, h2]
    teeth: [82, 23]                          # [public]
    normal_module: 0.00825                   # [public] 8.25 mm
    normal_pressure_angle_deg: 20            # [public]
    helix_angle_deg: 14                      # [public]
    face_width: 0.190                        # [assumed] sized for the same Hertzian load
                                             #   parameter F_t (u+1)/(b d_1 u) as the sun-planet
                                             #   mesh (gives 187 mm; see README)
    hand: left                               # [assumed] H1 same hand as the sun: opposing
                                             #   thrusts on the LSS
    position_angle_deg: 0                    # [assumed] line of centres H1 -> H2
    damping_ratio: 0.05                      # [assumed]
    stiffness_variation: {type: contact-ratio}  # [derived]
    error_amplitude: 5.0e-6                  # [assumed]
  - name: h3-h4                              # high-speed stage, middle wheel -> HSS pinion
    gears: [h3, h4]
    teeth: [88, 22]                          # [public]
    normal_module: 0.005                     # [public] 5 mm
    normal_pressure_angle_deg: 20            # [public]
    helix_angle_deg: 14                      # [public]
    face_width: 0.140                        # [assumed] same sizing rule (gives 136 mm)
    hand: right                              # [assumed] H3 same hand as H2 (H2 is right, the
                                             #   mate of a left H1): opposing thrusts on the
                                             #   middle shaft
    position_angle_deg: 0                    # [assumed] HSS position angle (H3 -> H4 line)
    damping_ratio: 0.05                      # [assumed]
    stiffness_variation: {type: contact-ratio}  # [derived]
    error_amplitude: 5.0e-6                  # [assumed]

flexible_rings:                              # the FE ring, used with --ring fe (model.ring: fe);
  - body: ring                               #   the rigid, fixed ring by default
    rim_thickness: 0.030                     # [assumed] 3 m_n below the tooth root (the public
                                             #   data give no rim); root radius, face width and
                                             #   teeth mass from the stage [derived]
    youngs_modulus: 2.06e11                  # [assumed] steel
    poisson_ratio: 0.3
    supports: {count: 24, radial: 1.4e9, tangential: 1.4e9, axial: 1.4e9}
                                             # [assumed] 24 bolts to the housing
                                             #   on the outer surface (wtg-1.5mw / lambda);
                                             #   elements: 145 [derived], prime to the 99 teeth
    mesh: ../../meshes/grc-750kw-ring-2d.msh       # the toothed ring in plane stress (meshes/
                                             #   make_case_meshes.sh), used with
                                             #   --set flexible_rings.0.rim=plane_stress
    mesh_3d: ../../meshes/grc-750kw-ring-3d.msh    # the same in 3-D hexahedra, used with
                                             #   --set flexible_rings.0.rim=solid (the axial
                                             #   support stiffness acts on it alone)

bearings:
  # radial: 5 MW GRC-scaled set (carrier 2 x 1.1e9, parallel-stage gear 2.03e9, pinion
  # 1.023e9 N/m) x 0.4347. axial: sum of the Nejad et al. 2016 table's axial values on the
  # matching shaft x 0.4347. No torsional support: the train turns freely between the loads.
  # damping [assumed]: 2 % of critical on the body's own mass, c = 2 (0.02) sqrt(k m)
  - {name: carrier-bearing, body: carrier, radial: 9.56e8, axial: 2.87e7, damping: {radial: 4.2e4, axial: 7.4e3}}  # [scaled] PLC-A+B 6.6e7
  - {name: h1-bearing, body: h1, radial: 8.82e8, axial: 3.96e7, damping: {radial: 2.7e4, axial: 5.6e3}}  # [scaled] IMS-PLC-A+B 9.1e7
  - {name: h2-bearing, body: h2, radial: 4.45e8, axial: 3.30e7, damping: {radial: 5.7e3, axial: 1.5e3}}  # [scaled] (IMS-A+B+C 1.52e8)/2
  - {name: h3-bearing, body: h3, radial: 8.82e8, axial: 3.30e7, damping: {radial: 1.5e4, axial: 2.9e3}}  # [scaled] (IMS-A+B+C 1.52e8)/2
  - {name: h4-bearing, body: h4, radial: 4.45e8, axial: 1.20e8, damping: {radial: 2.8e3, axial: 1.5e3}}  # [scaled] HS-A+B+C 2.77e8

shafts:
  - name: lss                                # sun shaft: sun -> LSS with H1 (so the sun is
    bodies: [sun, h1]                        #   restrained through H1's bearings, not fully
    beam:                                    #   floating)
      length: 0.80                           # [assumed] ~4 sun pitch diameters
      outer_diameter: 0.15                   # [assumed] 85 MPa shear at the rated sun torque
  - name: iss                                # middle shaft H2 -> H3
    bodies: [h2, h3]
    beam:
      length: 0.35                           # [assumed] distance between the two gear centres
      outer_diameter: 0.17                   # [assumed] below the H2 root diameter (175 mm)

loads:
  input: {body: carrier, torque: 324.07e3, speed_rpm: 22.1}   # [public] 750 kW / (22.1 rpm)
  output: {body: h4}                                          # [public] HSS to the generator

analyses:
  static: {revolution_steps: 72}            # sun-centre trajectory every 5 deg of the carrier
  modal: {method: dense}
  transient:
    duration: 1.0                           # [assumed] 36 planet mesh periods (36.5 Hz)
    skip: 0.3                               # [assumed] start-up left out of the statistics
    output_stride: 4                        # time series every 4th step (statistics: all)
