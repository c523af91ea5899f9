# The virtual machine of scripts/commission.sh: the twin's parameter file
# with the valve flow, stiffness and Coulomb friction of every axis moved by
# 15-30 % (seeded draws, either way). The workflow gives it only to the
# virtual ECU (`telecosim ecu --parameters`), as a real machine would hide
# its own; `telecosim identify` has to find them from the CAN logs.
# Actuator and joint non-linearity parameters of the telehandler twin, one
# entry per joint-space axis (DESIGN.md section 4). Units are in the key
# names: revolute axes use rad, rad/s, N.m; prismatic ones m, m/s, N.
# Values are plausible for an MRT 2260-class machine (docs/twin.md), chosen
# so that the paper's Table 1 gains are sensible; calibrate against logs.
physics_step_s: 0.002
# fast: the joint-space dynamics of the tree (docs/performance.md); reference:
# Simbody's own realisation each step, the same equations, ten times slower.
integration: fast
# The telescope sections are held together by a stiff spring-damper.
section_coupling_stiffness_N_m: 2.0e7
section_coupling_damping_Ns_m: 5.0e4
# One load-sensing variable pump feeds every axis through pressure-compensated
# valves (docs/twin.md, "Hydraulic circuit"). Plausible for the class: an
# engine of about 75 kW at working speed of which 40 kW reach the pump,
# 200 L/min, 300 bar.
hydraulics:
  pump_max_flow_m3_s: 3.333e-3       # 200 L/min
  margin_pressure_Pa: 2.0e6          # 20 bar load-sensing margin
  relief_pressure_Pa: 3.0e7          # 300 bar main relief
  power_limit_W: 40000
  overrunning_pressure_Pa: 3.0e6     # over-centre pilot pressure when lowering
  port_relief_pressure_Pa: 3.6e7     # load-holding valves' relief
# The panel on the hook: a sandwich panel 6 m x 1.2 m x 0.1 m held flat by a
# vacuum lifter, its centre 0.8 m below the hook; the cable swings.
payload:
  link: winch_link
  hook_to_panel_centre_m: 0.8
  panel_size_m: [6.0, 1.2, 0.1]
  sway_damping_ratio: 0.02

# hydraulic_damping: the valve's damping of the oil column's mode, sized for
# a damping ratio of about 0.2 at luff 0.3 rad, extension 2-6 m.
axes:
  slew:
    joints: [base_to_cylinder_joint]
    actuator: motor                    # slewing motor through its gear ring
    valve_flow_m3_s: 0.00101455          # 80 L/min: 0.2 rad/s
    hydraulic_motor_displacement_m3_rad: 6.67e-3
    max_effort_rate_Nm_s: 2.0e6
    hydraulic_stiffness_Nm_rad: 2.0e7
    hydraulic_damping_Nms_rad: 7.0e5
    compliance: true
    motor_inertia_kgm2: 5000
    motor_damping_Nms_rad: 2.0e4
    stiffness_Nm_rad: 3.97253e+07
    link_damping_Nms_rad: 1.0e4
    backlash: true
    backlash_half_gap_rad: 0.002
    restitution: 0.3
    friction: true
    static_friction_Nm: 8000
    coulomb_friction_Nm: 6219.29
    viscous_friction_Nms_rad: 2.0e4
    stribeck_speed_rad_s: 0.01
    stribeck_exponent: 2
    encoder_resolution_rad: 9.5873799e-5   # 2 pi / 2^16
  luff:
    joints: [cylinder_to_arm1_joint]
    actuator: cylinder                 # two lift cylinders on a pin triangle
    valve_flow_m3_s: 0.00227748            # 180 L/min
    cylinder_count: 2
    cylinder_bore_diameter_m: 0.125
    cylinder_rod_diameter_m: 0.08
    cylinder_base_pin_distance_m: 1.6  # turret pin to boom pivot
    cylinder_rod_pin_distance_m: 2.2   # boom pin to boom pivot
    cylinder_angle_at_zero_rad: 0.62
    max_effort_rate_Nm_s: 1.0e7
    hydraulic_stiffness_Nm_rad: 1.0e8
    hydraulic_damping_Nms_rad: 1.8e6
    motor_inertia_kgm2: 2.0e4
    motor_damping_Nms_rad: 1.0e5
    stiffness_Nm_rad: 2.37781e+08
    link_damping_Nms_rad: 5.0e4
    static_friction_Nm: 30000
    coulomb_friction_Nm: 16424.8
    viscous_friction_Nms_rad: 1.0e5
    stribeck_speed_rad_s: 0.005
    encoder_resolution_rad: 1.0e-4
  extension:
    joints: [arm_link1_to_arm2_joint, arm_link2_to_arm3_joint, arm_link3_to_arm4_joint]
    actuator: cylinder                 # one cylinder, chains drive the outer sections
    valve_flow_m3_s: 0.00246229            # 120 L/min
    cylinder_bore_diameter_m: 0.125
    cylinder_rod_diameter_m: 0.09
    cylinder_motion_ratio: 2
    max_effort_rate_N_s: 2.0e6
    hydraulic_stiffness_N_m: 5.0e7
    hydraulic_damping_Ns_m: 1.1e5
    motor_inertia_kg: 500
    motor_damping_Ns_m: 5000
    stiffness_N_m: 6.04785e+07
    link_damping_Ns_m: 5000
    static_friction_N: 6000
    coulomb_friction_N: 3260.85
    viscous_friction_Ns_m: 10000
    stribeck_speed_m_s: 0.01
    extension_friction_gain_per_m: 0.05
    load_friction_gain_per_kg: 2.0e-4
    encoder_resolution_m: 1.0e-3
  fork:
    joints: [arm_link4_to_armFork_joint]
    actuator: cylinder                 # carriage tilt cylinder on a pin triangle
    valve_flow_m3_s: 0.00115167            # 96 L/min: about 0.2 rad/s
    cylinder_bore_diameter_m: 0.16     # holds 3 t on the hook at 6 m extension on its
    cylinder_rod_diameter_m: 0.09      # rod side (port relief x annulus x lever arm)
    cylinder_base_pin_distance_m: 0.7
    cylinder_rod_pin_distance_m: 0.5
    cylinder_angle_at_zero_rad: 1.5708
    max_effort_rate_Nm_s: 2.0e6
    hydraulic_stiffness_Nm_rad: 2.0e6
    hydraulic_damping_Nms_rad: 1.2e4
    motor_inertia_kgm2: 50
    motor_damping_Nms_rad: 500
    stiffness_Nm_rad: 2.52238e+06
    link_damping_Nms_rad: 500
    static_friction_Nm: 800
    coulomb_friction_Nm: 413.045
    viscous_friction_Nms_rad: 1000
    encoder_resolution_rad: 1.0e-4
  basket:
    joints: [basket_link_to_armFork_joint]
    actuator: motor                    # rotator motor
    valve_flow_m3_s: 0.000321924            # 24 L/min: 0.3 rad/s
    hydraulic_motor_displacement_m3_rad: 1.333e-3
    max_effort_rate_Nm_s: 4.0e5
    hydraulic_stiffness_Nm_rad: 1.0e6
    hydraulic_damping_Nms_rad: 9.0e3
    motor_inertia_kgm2: 20
    motor_damping_Nms_rad: 200
    stiffness_Nm_rad: 726464
    link_damping_Nms_rad: 200
    backlash: true
    backlash_half_gap_rad: 0.003
    restitution: 0.3
    static_friction_Nm: 300
    coulomb_friction_Nm: 244.182
    viscous_friction_Nms_rad: 300
    encoder_resolution_rad: 1.5339808e-3   # 2 pi / 4096, single-turn CANopen encoder
    encoder_single_turn: true
  crane:
    joints: [basket_crane_link_to_basket_link]
    actuator: motor
    valve_flow_m3_s: 0.000251424            # 12 L/min: 0.2 rad/s
    hydraulic_motor_displacement_m3_rad: 1.0e-3
    max_effort_rate_Nm_s: 3.0e5
    hydraulic_stiffness_Nm_rad: 5.0e5
    hydraulic_damping_Nms_rad: 2.7e3
    motor_inertia_kgm2: 10
    motor_damping_Nms_rad: 100
    stiffness_Nm_rad: 604622
    link_damping_Nms_rad: 100
    static_friction_Nm: 300
    coulomb_friction_Nm: 258.923
    viscous_friction_Nms_rad: 200
    brake: true                       # held by its brake unless commanded
    encoder_resolution_rad: 1.0e-4
  winch:
    joints: [winch_link_to_basket_crane_link]
    actuator: motor                    # winch motor and drum
    valve_flow_m3_s: 0.000479019           # 40 L/min: 0.5 m/s
    hydraulic_motor_displacement_m3_m: 1.333e-3
    max_effort_rate_N_s: 2.0e5
    hydraulic_stiffness_N_m: 1.0e6
    hydraulic_damping_Ns_m: 3.5e3
    motor_inertia_kg: 20
    motor_damping_Ns_m: 200
    stiffness_N_m: 1.68923e+06
    link_damping_Ns_m: 100
    static_friction_N: 200
    coulomb_friction_N: 177.382
    viscous_friction_Ns_m: 200
    encoder_resolution_m: 1.0e-3
    encoder_multi_turn_range_m: 12
