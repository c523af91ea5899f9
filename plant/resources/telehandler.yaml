# Actuator and joint non-linearity parameters of the telehandler twin, one
# entry per joint-space axis (DESIGN.md section 4). Units are in the key
# names: revolute axes use rad, rad/s, N.m; prismatic ones m, m/s, N.
# Values are plausible for an MRT 2260-class machine (docs/twin.md), chosen
# so that the paper's Table 1 gains are sensible; calibrate against logs.
physics_step_s: 0.002
# The telescope sections are held together by a stiff spring-damper.
section_coupling_stiffness_N_m: 2.0e7
section_coupling_damping_Ns_m: 5.0e4
payload_link: winch_link

axes:
  slew:
    joints: [base_to_cylinder_joint]
    max_speed_rad_s: 0.2
    max_effort_Nm: 400000
    max_effort_rate_Nm_s: 2.0e6
    hydraulic_stiffness_Nm_rad: 2.0e7
    compliance: true
    motor_inertia_kgm2: 5000
    motor_damping_Nms_rad: 2.0e4
    stiffness_Nm_rad: 5.0e7
    link_damping_Nms_rad: 1.0e4
    backlash: true
    backlash_half_gap_rad: 0.002
    restitution: 0.3
    friction: true
    static_friction_Nm: 8000
    coulomb_friction_Nm: 5000
    viscous_friction_Nms_rad: 2.0e4
    stribeck_speed_rad_s: 0.01
    stribeck_exponent: 2
    encoder_resolution_rad: 9.5873799e-5   # 2 pi / 2^16
  luff:
    joints: [cylinder_to_arm1_joint]
    max_speed_rad_s: 0.08
    max_effort_Nm: 2.5e6
    max_effort_rate_Nm_s: 1.0e7
    hydraulic_stiffness_Nm_rad: 1.0e8
    motor_inertia_kgm2: 2.0e4
    motor_damping_Nms_rad: 1.0e5
    stiffness_Nm_rad: 2.0e8
    link_damping_Nms_rad: 5.0e4
    static_friction_Nm: 30000
    coulomb_friction_Nm: 20000
    viscous_friction_Nms_rad: 1.0e5
    stribeck_speed_rad_s: 0.005
    encoder_resolution_rad: 1.0e-4
  extension:
    joints: [arm_link1_to_arm2_joint, arm_link2_to_arm3_joint, arm_link3_to_arm4_joint]
    max_speed_m_s: 0.3
    max_effort_N: 300000
    max_effort_rate_N_s: 2.0e6
    hydraulic_stiffness_N_m: 5.0e7
    motor_inertia_kg: 500
    motor_damping_Ns_m: 5000
    stiffness_N_m: 5.0e7
    link_damping_Ns_m: 5000
    static_friction_N: 6000
    coulomb_friction_N: 4000
    viscous_friction_Ns_m: 10000
    stribeck_speed_m_s: 0.01
    extension_friction_gain_per_m: 0.05
    load_friction_gain_per_kg: 2.0e-4
    encoder_resolution_m: 1.0e-3
  fork:
    joints: [arm_link4_to_armFork_joint]
    max_speed_rad_s: 0.3
    max_effort_Nm: 200000
    max_effort_rate_Nm_s: 2.0e6
    hydraulic_stiffness_Nm_rad: 2.0e6
    motor_inertia_kgm2: 50
    motor_damping_Nms_rad: 500
    stiffness_Nm_rad: 2.0e6
    link_damping_Nms_rad: 500
    static_friction_Nm: 800
    coulomb_friction_Nm: 500
    viscous_friction_Nms_rad: 1000
    encoder_resolution_rad: 1.0e-4
  basket:
    joints: [basket_link_to_armFork_joint]
    max_speed_rad_s: 0.3
    max_effort_Nm: 40000
    max_effort_rate_Nm_s: 4.0e5
    hydraulic_stiffness_Nm_rad: 1.0e6
    motor_inertia_kgm2: 20
    motor_damping_Nms_rad: 200
    stiffness_Nm_rad: 1.0e6
    link_damping_Nms_rad: 200
    backlash: true
    backlash_half_gap_rad: 0.003
    restitution: 0.3
    static_friction_Nm: 300
    coulomb_friction_Nm: 200
    viscous_friction_Nms_rad: 300
    encoder_resolution_rad: 1.5339808e-3   # 2 pi / 4096, single-turn CANopen encoder
    encoder_single_turn: true
  crane:
    joints: [basket_crane_link_to_basket_link]
    max_speed_rad_s: 0.2
    max_effort_Nm: 30000
    max_effort_rate_Nm_s: 3.0e5
    hydraulic_stiffness_Nm_rad: 5.0e5
    motor_inertia_kgm2: 10
    motor_damping_Nms_rad: 100
    stiffness_Nm_rad: 5.0e5
    link_damping_Nms_rad: 100
    static_friction_Nm: 300
    coulomb_friction_Nm: 200
    viscous_friction_Nms_rad: 200
    brake: true                       # held by its brake unless commanded
    encoder_resolution_rad: 1.0e-4
  winch:
    joints: [winch_link_to_basket_crane_link]
    max_speed_m_s: 0.5
    max_effort_N: 20000
    max_effort_rate_N_s: 2.0e5
    hydraulic_stiffness_N_m: 1.0e6
    motor_inertia_kg: 20
    motor_damping_Ns_m: 200
    stiffness_N_m: 2.0e6
    link_damping_Ns_m: 100
    static_friction_N: 200
    coulomb_friction_N: 150
    viscous_friction_Ns_m: 200
    encoder_resolution_m: 1.0e-3
    encoder_multi_turn_range_m: 12
