# 1.5 MW wind-turbine gearbox of the seed paper (Adv. Mech. Eng. 2015,
# doi 10.1177/1687814015575960) -- a documented SUBSTITUTE, not the paper's data.
#
# The paper's parameter table (Table 1) is not available. This case is the GRC 750 kW gearbox
# (cases/grc-750kw, NREL/TP-5000-47773) scaled to the paper's rated input torque, 880 kN m at
# 16.3 rpm (1.50 MW), with the similarity laws: lengths (modules, face widths, bores, shaft
# sizes) x lambda = (880 / 324.07)^(1/3) = 1.39513, masses x lambda^3 = 2.7155, inertias
# x lambda^5 = 5.2853, bearing stiffnesses x lambda. Tooth counts, angles and hands are kept.
# Blank masses, inertias and ISO 6336-1 mesh stiffnesses are derived by HyGear from the scaled
# tooth data. The arithmetic is in derive.py (`python3 cases/wtg-1.5mw/derive.py`).
# Tags: [paper] seed paper, [GRC] public GRC geometry, [GRC case] choice kept from
# cases/grc-750kw, [scaled] GRC case value x factor, [derived] HyGear, [assumed] engineering
# choice. All values SI.
name: wtg-1.5mw
description: >-
  SUBSTITUTE for the seed paper's 1.5 MW gearbox (its parameter table is unavailable): the
  NREL GRC 750 kW geometry scaled to 880 kN m rated input torque at 16.3 rpm (lengths ~ T^1/3,
  tooth counts kept), masses/inertias/mesh stiffnesses derived by HyGear, bearing stiffnesses
  ~ T^1/3; planet-1 pin error and a ring position error for the sun-centre trajectory.

model:
  dof_set: helical                # [paper] x, y, z, rotation per body: 9 bodies, 36 DOF

bodies:
  - name: carrier
    mass: 3193                    # [scaled] GRC case 1176 kg x 2.7155
    inertia: 610.5                # [scaled] GRC case 115.5 kg m^2 x 5.2853
  - name: ring
    fixed: true                   # [paper] ring fixed to the housing
    position_error: {x: 50.0e-6}  # [assumed] ring manufacturing/assembly error: ring centre
                                  #   50 um off the carrier axis (paper gives no value/units)
  - name: sun
    bore_diameter: 0.0            # [GRC case] solid sun; mass, inertia [derived]
  - name: h1                      # 82-tooth wheel on the low-speed shaft (with the sun)
    bore_diameter: 0.34878        # [scaled] GRC 0.25 m x lambda; [derived]
  - name: h2                      # 23-tooth pinion, middle-speed shaft
    bore_diameter: 0.0            # [GRC case] integral pinion; [derived]
  - name: h3                      # 88-tooth wheel, middle-speed shaft
    bore_diameter: 0.20927        # [scaled] GRC 0.15 m x lambda; [derived]
  - name: h4                      # 22-tooth pinion, high-speed shaft (output)
    bore_diameter: 0.0            # [GRC case] integral pinion; [derived]

planetary_stages:
  - name: ps
    sun: sun
    ring: ring
    carrier: carrier
    teeth: {sun: 21, planet: 39, ring: 99}   # [GRC] kept
    normal_module: 0.013951                  # [scaled] 10 mm x lambda
    normal_pressure_angle_deg: 20            # [GRC]
    helix_angle_deg: 7.5                     # [GRC]
    face_width: 0.31739                      # [scaled] 227.5 mm x lambda
    sun_hand: left                           # [GRC case, assumed]
    planets:
      count: 3                               # [paper] three planets, equally spaced
      bore_diameter: 0.41854                 # [scaled] 0.30 m x lambda; mass, inertia [derived]
      position_errors:                       # [assumed] planet pin position error on planet 1:
        - {tangential: 50.0e-6}              #   50 um tangential (the paper studies position
        - {}                                 #   errors but its values carry no units)
        - {}
    sun_planet:
      damping_ratio: 0.05                    # [assumed] 5 %
      stiffness_variation: {type: contact-ratio}  # [derived] contact-line length (eps_alpha,
                                             #   eps_beta), doc/theory.md; the paper's 7-term
                                             #   Fourier coefficients are not available
      error_amplitude: 5.0e-6                # [assumed] transmission error e_a at mesh frequency,
                                             #   5 um (the paper gives no value)
      accuracy_grade: 5                      # [assumed] ISO 1328-1 class of sun and planets:
                                             #   sets f_pb, f_falpha of ISO 6336-1 K_v (the
                                             #   explicit error_amplitude above is kept)
    ring_planet:                             # as the sun-planet meshes
      damping_ratio: 0.05
      stiffness_variation: {type: contact-ratio}
      error_amplitude: 5.0e-6
      accuracy_grade: 5
    planet_bearing:
      radial: 3.64e9                         # [scaled] GRC 2.61e9 x lambda
      axial: 1.40e8                          # [scaled] GRC 1.0e8 x lambda
      damping: {radial: 3.8e4, axial: 7.4e3}  # [assumed] 2 % of critical: 2 (0.02) sqrt(k m_planet)

meshes:
  - name: h1-h2
    gears: [h1, h2]
    teeth: [82, 23]                          # [GRC] kept
    normal_module: 0.011510                  # [scaled] 8.25 mm x lambda
    normal_pressure_angle_deg: 20            # [GRC]
    helix_angle_deg: 14                      # [GRC]
    face_width: 0.26507                      # [scaled] GRC case 190 mm x lambda
    hand: left                               # [GRC case, assumed]
    position_angle_deg: 0                    # [assumed] line of centres H1 -> H2
    damping_ratio: 0.05                      # [assumed]
    stiffness_variation: {type: contact-ratio}  # [derived]
    error_amplitude: 5.0e-6                  # [assumed] as the planet meshes
    accuracy_grade: 5                        # [assumed] as the planet meshes
  - name: h3-h4
    gears: [h3, h4]
    teeth: [88, 22]                          # [GRC] kept
    normal_module: 0.0069756                 # [scaled] 5 mm x lambda
    normal_pressure_angle_deg: 20            # [GRC]
    helix_angle_deg: 14                      # [GRC]
    face_width: 0.19532                      # [scaled] GRC case 140 mm x lambda
    hand: right                              # [GRC case, assumed]
    position_angle_deg: 0                    # [paper/assumed] HSS position angle (H3 -> H4 line of
                                             #   centres); the paper sweeps -20..340 deg
    damping_ratio: 0.05                      # [assumed]
    stiffness_variation: {type: contact-ratio}  # [derived]
    error_amplitude: 5.0e-6                  # [assumed] as the planet meshes
    accuracy_grade: 5                        # [assumed] as the planet meshes

flexible_rings:                              # the FE ring, used with --ring fe (model.ring: fe);
  - body: ring                               #   the rigid, fixed ring by default
    rim_thickness: 0.041853                  # [assumed] 3 m_n below the tooth root
                                             #   (shared/notes/fe-ring.md); root radius, face
                                             #   width and teeth mass from the stage [derived]
    youngs_modulus: 2.06e11                  # [assumed] steel
    poisson_ratio: 0.3
    supports: {count: 24, radial: 2.0e9, tangential: 2.0e9, axial: 2.0e9}
                                             # [assumed] 24 bolts to the housing
                                             #   on the outer surface; elements: 145 [derived],
                                             #   the first count >= 144 prime to the 99 teeth
    mesh: ../../meshes/wtg-1.5mw-ring-2d.msh       # the toothed ring in plane stress (meshes/
                                             #   make_case_meshes.sh), used with
                                             #   --set flexible_rings.0.rim=plane_stress
    mesh_3d: ../../meshes/wtg-1.5mw-ring-3d.msh    # the same in 3-D hexahedra, used with
                                             #   --set flexible_rings.0.rim=solid (the axial
                                             #   support stiffness acts on it alone)

bearings:                                    # [scaled] GRC case (radial, axial) x lambda
  # damping [assumed]: 2 % of critical on the body's own mass, c = 2 (0.02) sqrt(k m)
  - {name: carrier-bearing, body: carrier, radial: 1.33e9, axial: 4.00e7, damping: {radial: 8.2e4, axial: 1.4e4}}
  - {name: h1-bearing, body: h1, radial: 1.23e9, axial: 5.52e7, damping: {radial: 5.2e4, axial: 1.1e4}}
  - {name: h2-bearing, body: h2, radial: 6.21e8, axial: 4.60e7, damping: {radial: 1.1e4, axial: 3.0e3}}
  - {name: h3-bearing, body: h3, radial: 1.23e9, axial: 4.60e7, damping: {radial: 2.9e4, axial: 5.6e3}}
  - {name: h4-bearing, body: h4, radial: 6.21e8, axial: 1.67e8, damping: {radial: 5.5e3, axial: 2.8e3}}

shafts:
  - name: lss                                # sun shaft to the LSS with H1: the sun is
    bodies: [sun, h1]                        #   restrained through H1's bearings
    beam:
      length: 1.1161                         # [scaled] GRC case 0.80 m x lambda
      outer_diameter: 0.20927                # [scaled] GRC case 0.15 m x lambda
  - name: iss                                # middle-speed shaft H2 -> H3
    bodies: [h2, h3]
    beam:
      length: 0.48830                        # [scaled] GRC case 0.35 m x lambda
      outer_diameter: 0.23717                # [scaled] GRC case 0.17 m x lambda

loads:
  input: {body: carrier, torque: 880.0e3, speed_rpm: 16.3}   # [paper] rated input torque
  output: {body: h4}                                         # [paper] HSS to the generator

analyses:
  static: {revolution_steps: 72}             # sun-centre trajectory every 5 deg of the carrier
  modal: {method: dense}
  transient:                                 # seed paper Figs 6-7, 16-17
    duration: 1.0                            # [assumed] 27 planet mesh periods (26.9 Hz)
    skip: 0.3                                # [assumed] start-up left out of the statistics
    output_stride: 4                         # time series every 4th step (statistics: all)
    vtk: {stride: 800, scale: 20}            # ParaView series (doc/paraview.md): 20 steps, ~2.7 MB
