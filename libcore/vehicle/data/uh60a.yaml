# UH-60A-class four-bladed articulated-rotor utility helicopter: the class of the paper's
# vehicle (vehicle-data.md). GenHel constants as transcribed in the public repository
# terragord7/J-GenHel H60_constants.jl ("J-GenHel" below), US units converted by the loader. Body axes x forward,
# y starboard, z down from the CG; positions from the GenHel stations (FS aft, WL up, BL right,
# inches) relative to the CG at FS 358.0, WL 248.2, BL 0: x = FS_cg - FS, z = WL_cg - WL, y = BL.
# The fuselage tables of GenHel (H60fuselage.mat) are binary and not transcribed: the Lynx
# coefficient shapes are used, scaled to a UH-60A flat-plate drag area of about 2.4 m^2 (assumed).
name: UH-60A
description: Articulated-rotor utility helicopter of the paper's class (GenHel UH-60A data set).
mass: {value: 16000, unit: lb, source: "J-GenHel WEIGHT (gross weight incl. blades); vehicle-data.md"}
inertia:
  ixx: {value: 4659, unit: slug*ft^2, source: "J-GenHel IX; vehicle-data.md (slug ft^2)"}
  iyy: {value: 38512, unit: slug*ft^2, source: "J-GenHel IY; vehicle-data.md"}
  izz: {value: 36796, unit: slug*ft^2, source: "J-GenHel IZ; vehicle-data.md"}
  ixz: {value: 1882, unit: slug*ft^2, source: "J-GenHel IXZ; vehicle-data.md"}
main_rotor:
  blades: {value: 4, unit: "-", source: "J-GenHel NB"}
  radius: {value: 26.83, unit: ft, source: "J-GenHel R"}
  chord: {value: 1.73, unit: ft, source: "J-GenHel CHORDT = CHORDR"}
  omega: {value: 27.0, unit: rad/s, source: "J-GenHel OMEGA"}
  lift_slope: {value: 6.5, unit: 1/rad, source: "J-GenHel LIFTSLOPE"}
  twist: {value: -16.2, unit: deg, source: "assumed: linear fit of the J-GenHel TWISTTABTHET non-linear twist between 0.2 R and 0.9 R"}
  delta0: {value: 0.008, unit: "-", source: "J-GenHel CD0"}
  delta2: {value: 9.5, unit: "-", source: "assumed: drag rise with thrust of the order used for articulated rotors of this class (not in J-GenHel, which uses airfoil tables)"}
  flap_inertia: {value: 1512.6, unit: slug*ft^2, source: "J-GenHel IBETA"}
  flap_spring: {value: 0.0, unit: N*m/rad, source: "J-GenHel KFLAP = 0 (articulated)"}
  hinge_offset: {value: 1.25, unit: ft, source: "J-GenHel HOFFSET"}
  shaft_tilt: {value: 3.0, unit: deg, source: "J-GenHel ITHSH = -3 (forward); vehicle-data.md"}
  hub_position: {value: [16.75, 0.0, -66.8], unit: in, source: "J-GenHel FSMR 341.25, WLMR 315.0, BLMR 0 relative to the CG station"}
tail_rotor:
  blades: {value: 4, unit: "-", source: "assumed: the UH-60A tail rotor has four blades (public type data; not in J-GenHel)"}
  radius: {value: 5.5, unit: ft, source: "J-GenHel RTR"}
  chord: {value: 0.81, unit: ft, source: "J-GenHel CHRDTR"}
  gearing: {value: 4.61556, unit: "-", source: "J-GenHel GEARTR = OmegaTR / OMEGA = 124.62 / 27.0"}
  lift_slope: {value: 5.73, unit: 1/rad, source: "J-GenHel a0TR"}
  twist: {value: -17.2, unit: deg, source: "J-GenHel twistTR"}
  delta0: {value: 0.0087, unit: "-", source: "J-GenHel D0TR"}
  delta2: {value: 5.0, unit: "-", source: "assumed: of the order of the Lynx tail rotor (J-GenHel uses an angle-of-attack polynomial)"}
  flap_inertia: {value: 3.10, unit: slug*ft^2, source: "J-GenHel IbTR"}
  flap_spring: {value: 0.0, unit: N*m/rad, source: "assumed: no flap spring (not in J-GenHel)"}
  tan_delta3: {value: -0.7002075, unit: "-", source: "J-GenHel TD3TR = 0.7002 (pitch decreases with flap-up), sign converted to theta = theta0 + k3 beta0"}
  cant: {value: 20.0, unit: deg, source: "J-GenHel CantTR; vehicle-data.md"}
  hub_position: {value: [-374.0, -14.0, -76.5], unit: in, source: "J-GenHel FSTR 732.0, BLTR -14.0, WLTR 324.7 relative to the CG station"}
fuselage:
  side_area: {value: 75.6, unit: m^2, source: "assumed: Lynx side/plan ratio 32/24 times the plan area below"}
  plan_area: {value: 56.7, unit: m^2, source: "assumed: 2.4 m^2 flat-plate drag area / Lynx CD(0) 0.04233"}
  length: {value: 15.3, unit: m, source: "assumed: UH-60A fuselage length class (Lynx 12 m scaled by the rotor radius ratio 1.28)"}
  aero_centre: {value: [12.5, 0.0, 14.2], unit: in, source: "J-GenHel FSfus 345.5, WLfus 234.0 relative to the CG station"}
  alpha: {value: [-21, -18, -15, -12, -9, -6, -3, 0, 3, 6, 9, 12, 15, 18, 21], unit: deg, source: "assumed: Lynx shape (helisim Lynx.py FuselajeA al grid)"}
  cd_alpha: {value: [.06661, .06010, .05531, .04991, .04707, .04561, .04421, .04233, .04245, .04372, .04486, .04685, .04926, .05170, .05613], unit: "-", source: "assumed: Lynx shape (helisim Lynx.py cDa)"}
  cl_alpha: {value: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], unit: "-", source: "assumed: zero (Lynx data: the helisim cL table is a copy of its cm table (transcription slip, see vehicle-data.md) and no second source was found)"}
  cm_alpha: {value: [-.02415, -.02210, -.02015, -.01803, -.01588, -.01351, -.01074, -.00747, -.00421, -.00085, .00237, .00573, .00875, .01197, .01433], unit: "-", source: "assumed: Lynx shape (helisim Lynx.py cm)"}
  beta: {value: [-21, -18, -15, -12, -9, -6, -3, 0, 3, 6, 9, 12, 15, 18, 21], unit: deg, source: "assumed: Lynx shape (helisim Lynx.py FuselajeA be grid)"}
  cd_beta: {value: [.05532, .04096, .02863, .01842, .01040, .00464, .00116, 0, .00116, .00464, .01040, .01842, .02863, .04096, .05532], unit: "-", source: "assumed: Lynx shape (helisim Lynx.py cDb)"}
  cy_beta: {value: [.17547, .15138, .12677, .10178, .07653, .05110, .02557, 0, -.02557, -.05110, -.07653, -.10178, -.12677, -.15138, -.17547], unit: "-", source: "assumed: Lynx shape (helisim Lynx.py cY)"}
  croll_beta: {value: [-.00697, -.00472, -.00270, -.00097, 0, 0, 0, 0, 0, 0, 0, .00097, .00270, .00472, .00697], unit: "-", source: "assumed: Lynx shape (helisim Lynx.py cl (rolling moment))"}
  cn_beta: {value: [-.01704, -.01461, -.01217, -.00974, -.00730, -.00487, -.00243, 0, .00243, .00487, .00730, .00974, .01217, .01461, .01704], unit: "-", source: "assumed: Lynx shape (helisim Lynx.py cn)"}
  cd_alpha90: {value: 0.3480, unit: "-", source: "assumed: Lynx value (helisim Lynx.py cDa90)"}
  cd_beta90: {value: 0.4784, unit: "-", source: "assumed: Lynx value (helisim Lynx.py cDb90)"}
  cm_90: {value: 0.03, unit: "-", source: "assumed: Lynx value (helisim Lynx.py cm90)"}
  croll_90: {value: 0.01, unit: "-", source: "assumed: Lynx value (helisim Lynx.py cl90)"}
  cn_90: {value: 0.1, unit: "-", source: "assumed: Lynx value (helisim Lynx.py cn90)"}
tailplane:
  area: {value: 45.0, unit: ft^2, source: "J-GenHel STAIL[1]; vehicle-data.md"}
  incidence: {value: 0.0, unit: deg, source: "assumed: stabilator fixed at 0 deg (J-GenHel ITAIL[1] = 0; the stabilator schedule is not modelled)"}
  position: {value: [-342.0, 0.0, 4.2], unit: in, source: "J-GenHel FSTAIL[1] 700, WLTAIL[1] 244 relative to the CG station"}
  angle: {value: [-90, -80, -70, -60, -50, -40, -30, -25, -20, -15, -10, -5, 0, 5, 10, 15, 20, 25, 30, 40, 50, 60, 70, 80, 90], unit: deg, source: "J-GenHel ALTAIL[1]"}
  lift: {value: [0, -0.294, -0.558, -0.745, -0.847, -0.847, -0.970, -1.030, -1.030, -0.930, -0.710, -0.356, 0, 0.356, 0.71, 0.93, 1.03, 1.03, 0.97, 0.847, 0.847, 0.745, 0.558, 0.294, 0], unit: "-", source: "J-GenHel CLTAIL[1]"}
  drag: {value: [1.2000, 1.1610, 1.0500, 0.8880, 0.7020, 0.5310, 0.4300, 0.3700, 0.3600, 0.1900, 0.0400, 0.0220, 0.01, 0.022, 0.04, 0.19, 0.36, 0.37, 0.43, 0.531, 0.702, 0.888, 1.05, 1.161, 1.2], unit: "-", source: "J-GenHel CDTAIL[1]"}
  stall_rounding: {value: 2.0, unit: deg, source: "assumed: the stall corner of the lift table rounded by a parabola over +-2 deg (a real section stalls gradually; keeps the model C1 for the maneuver NLP)"}
fin:
  area: {value: 32.3, unit: ft^2, source: "J-GenHel STAIL[2]; vehicle-data.md"}
  incidence: {value: 0.0, unit: deg, source: "J-GenHel ITAIL[2]"}
  position: {value: [-337.0, 0.0, -24.8], unit: in, source: "J-GenHel FSTAIL[2] 695, WLTAIL[2] 273 relative to the CG station"}
  angle: {value: [-90, -80, -70, -60, -50, -40, -30, -25, -20, -15, -10, -5, 0, 5, 10, 15, 20, 25, 30, 40, 50, 60, 70, 80, 90], unit: deg, source: "J-GenHel ALTAIL[2]"}
  lift: {value: [0, -0.12, -0.28, -0.46, -0.66, -0.88, -1.0, -1.0, -0.93, -0.73, -0.5, -0.28, -0.06, 0.16, 0.38, 0.61, 0.82, 0.89, 0.89, 0.80, 0.63, 0.48, 0.32, 0.17, 0.0], unit: "-", source: "J-GenHel CLTAIL[2] (cambered fin)"}
  drag: {value: [1.1, 1.025, 0.965, 0.875, 0.745, 0.575, 0.36, 0.265, 0.174, 0.118, 0.066, 0.033, 0.018, 0.021, 0.044, 0.092, 0.162, 0.248, 0.355, 0.58, 0.75, 0.875, 0.965, 1.02, 1.08], unit: "-", source: "J-GenHel CDTAIL[2]"}
  stall_rounding: {value: 2.0, unit: deg, source: "assumed: the stall corner of the lift table rounded by a parabola over +-2 deg (a real section stalls gradually; keeps the model C1 for the maneuver NLP)"}
downwash:
  wake_factor: {value: 2.0, unit: "-", source: "momentum theory: the fully developed far wake has twice the disc induced velocity"}
  transition: {value: 1.0, unit: m, source: "assumed: smoothing width of the wake edge"}
engines:
  count: {value: 2, unit: "-", source: "vehicle-data.md (twin-engine)"}
  takeoff_power: {value: 1622, unit: hp, source: "assumed: T700-GE-700 intermediate rating (public engine data), each"}
  max_continuous_power: {value: 1262, unit: hp, source: "assumed: T700-GE-700 maximum continuous rating (public engine data), each"}
  transmission_loss: {value: 0.1, unit: "-", source: "assumed: as the Lynx (helisim motor.P)"}
  lapse_exponent: {value: 0.85, unit: "-", source: "assumed: as the Lynx (helisim motor.x)"}
controls:
  a1:
    min: {value: -10.0, unit: deg, source: "assumed: lateral cyclic range of this class (J-GenHel mixing gains give blade angles from stick inches, not transcribed)"}
    max: {value: 10.0, unit: deg, source: "assumed: as min"}
  b1:
    min: {value: -10.0, unit: deg, source: "assumed: longitudinal cyclic range of this class"}
    max: {value: 15.0, unit: deg, source: "assumed: longitudinal cyclic range of this class"}
  theta0_mr:
    min: {value: 0.0, unit: deg, source: "assumed: collective range of this class"}
    max: {value: 25.0, unit: deg, source: "assumed: collective range of this class"}
  theta0_tr:
    min: {value: -15.0, unit: deg, source: "assumed: pedal range (J-GenHel TRBIAS 21.98 deg, TRGAIN -9.142 deg/in)"}
    max: {value: 30.0, unit: deg, source: "assumed: pedal range"}
