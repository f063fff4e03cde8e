<mujoco model="tiny00">
  <compiler meshdir="meshes" texturedir="textures" angle="degree"/>
  <visual>
    <global offwidth="1024" offheight="1024" fovy="60"/>
    <quality offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.38 0.38 0.38" specular="0.05 0.05 0.05"/>
    <map znear="0.002" zfar="10"/>
  </visual>
  <statistic center="4.025 3.15 1.3" extent="5.111"/>
  <default>
    <geom type="mesh" contype="0" conaffinity="0"/>
    <mesh inertia="shell"/>
  </default>
  <asset>
    <texture name="tex_floor_r0" type="2d" file="floor_r0.png"/>
    <texture name="tex_floor_r1" type="2d" file="floor_r1.png"/>
    <texture name="tex_floor_r2" type="2d" file="floor_r2.png"/>
    <texture name="tex_floor_r3" type="2d" file="floor_r3.png"/>
    <texture name="tex_wall_r1" type="2d" file="wall_r1.png"/>
    <texture name="tex_wall_r2" type="2d" file="wall_r2.png"/>
    <material name="mat_floor_r0" texture="tex_floor_r0" rgba="1 1 1 1" specular="0" shininess="0"/>
    <material name="mat_wall_r0" rgba="0.6626 0.6379 0.8255 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r1" texture="tex_floor_r1" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_wall_r1" texture="tex_wall_r1" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_floor_r2" texture="tex_floor_r2" rgba="1 1 1 1" specular="0.3" shininess="0.5"/>
    <material name="mat_wall_r2" texture="tex_wall_r2" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_floor_r3" texture="tex_floor_r3" rgba="1 1 1 1" specular="0.2" shininess="0.3"/>
    <material name="mat_wall_r3" rgba="0.8374 0.7971 0.6851 1" specular="0.1" shininess="0.2"/>
    <material name="mat_ceiling" rgba="0.95 0.95 0.94 1" specular="0.1" shininess="0.2"/>
    <material name="mat_exterior" rgba="0.85 0.84 0.8 1" specular="0.1" shininess="0.2"/>
    <material name="mat_thresholds" rgba="0.55 0.42 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_door_frames" rgba="0.96 0.95 0.92 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_plant_pot" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_plant_leaves" rgba="0.16 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_body" rgba="0.25 0.18 0.14 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_mirror" rgba="0.75 0.82 0.85 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_stove_body" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_stove_top" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_stove_burner" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_sink_body" rgba="0.5 0.55 0.6 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_sink_top" rgba="0.85 0.82 0.78 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_sofa_base" rgba="0.28 0.3 0.36 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_sofa_feet" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_sofa_cushion" rgba="0.336 0.36 0.432 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_rug_rug" rgba="0.8 0.62 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_rug_border" rgba="1 0.837 0.405 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_lamp_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_lamp_shade" rgba="0.9 0.85 0.8 1" specular="0.1" shininess="0.2"/>
    <mesh name="floor_r0" file="floor_r0.obj"/>
    <mesh name="wall_r0" file="wall_r0.obj"/>
    <mesh name="floor_r1" file="floor_r1.obj"/>
    <mesh name="wall_r1" file="wall_r1.obj"/>
    <mesh name="floor_r2" file="floor_r2.obj"/>
    <mesh name="wall_r2" file="wall_r2.obj"/>
    <mesh name="floor_r3" file="floor_r3.obj"/>
    <mesh name="wall_r3" file="wall_r3.obj"/>
    <mesh name="ceiling" file="ceiling.obj"/>
    <mesh name="exterior" file="exterior.obj"/>
    <mesh name="thresholds" file="thresholds.obj"/>
    <mesh name="door_frames" file="door_frames.obj"/>
    <mesh name="o0_plant_pot" file="o0_plant_pot.obj"/>
    <mesh name="o0_plant_leaves" file="o0_plant_leaves.obj"/>
    <mesh name="o1_sink_body" file="o1_sink_body.obj"/>
    <mesh name="o1_sink_basin" file="o1_sink_basin.obj"/>
    <mesh name="o1_sink_mirror" file="o1_sink_mirror.obj"/>
    <mesh name="o2_stove_body" file="o2_stove_body.obj"/>
    <mesh name="o2_stove_top" file="o2_stove_top.obj"/>
    <mesh name="o2_stove_burner" file="o2_stove_burner.obj"/>
    <mesh name="o3_sink_body" file="o3_sink_body.obj"/>
    <mesh name="o3_sink_top" file="o3_sink_top.obj"/>
    <mesh name="o3_sink_basin" file="o3_sink_basin.obj"/>
    <mesh name="o4_sofa_base" file="o4_sofa_base.obj"/>
    <mesh name="o4_sofa_feet" file="o4_sofa_feet.obj"/>
    <mesh name="o4_sofa_cushion" file="o4_sofa_cushion.obj"/>
    <mesh name="o5_rug_rug" file="o5_rug_rug.obj"/>
    <mesh name="o5_rug_border" file="o5_rug_border.obj"/>
    <mesh name="o6_lamp_metal" file="o6_lamp_metal.obj"/>
    <mesh name="o6_lamp_shade" file="o6_lamp_shade.obj"/>
  </asset>
  <worldbody>
    <light type="directional" dir="-0.35 -0.55 -0.76" castshadow="false" diffuse="0.32 0.32 0.32" specular="0 0 0"/>
    <light type="directional" dir="0.6 0.25 -0.76" castshadow="false" diffuse="0.2 0.2 0.2" specular="0 0 0"/>
    <light type="directional" dir="0.15 0.3 0.94" castshadow="false" diffuse="0.3 0.3 0.3" specular="0 0 0"/>
    <geom name="floor_r0" mesh="floor_r0" material="mat_floor_r0" group="0"/>
    <geom name="wall_r0" mesh="wall_r0" material="mat_wall_r0" group="1"/>
    <geom name="floor_r1" mesh="floor_r1" material="mat_floor_r1" group="0"/>
    <geom name="wall_r1" mesh="wall_r1" material="mat_wall_r1" group="1"/>
    <geom name="floor_r2" mesh="floor_r2" material="mat_floor_r2" group="0"/>
    <geom name="wall_r2" mesh="wall_r2" material="mat_wall_r2" group="1"/>
    <geom name="floor_r3" mesh="floor_r3" material="mat_floor_r3" group="0"/>
    <geom name="wall_r3" mesh="wall_r3" material="mat_wall_r3" group="1"/>
    <geom name="ceiling" mesh="ceiling" material="mat_ceiling" group="1"/>
    <geom name="exterior" mesh="exterior" material="mat_exterior" group="1"/>
    <geom name="thresholds" mesh="thresholds" material="mat_thresholds" group="0"/>
    <geom name="door_frames" mesh="door_frames" material="mat_door_frames" group="1"/>
    <geom name="o0_plant_pot" mesh="o0_plant_pot" material="mat_o0_plant_pot" group="2"/>
    <geom name="o0_plant_leaves" mesh="o0_plant_leaves" material="mat_o0_plant_leaves" group="2"/>
    <geom name="o1_sink_body" mesh="o1_sink_body" material="mat_o1_sink_body" group="2"/>
    <geom name="o1_sink_basin" mesh="o1_sink_basin" material="mat_o1_sink_basin" group="2"/>
    <geom name="o1_sink_mirror" mesh="o1_sink_mirror" material="mat_o1_sink_mirror" group="2"/>
    <geom name="o2_stove_body" mesh="o2_stove_body" material="mat_o2_stove_body" group="2"/>
    <geom name="o2_stove_top" mesh="o2_stove_top" material="mat_o2_stove_top" group="2"/>
    <geom name="o2_stove_burner" mesh="o2_stove_burner" material="mat_o2_stove_burner" group="2"/>
    <geom name="o3_sink_body" mesh="o3_sink_body" material="mat_o3_sink_body" group="2"/>
    <geom name="o3_sink_top" mesh="o3_sink_top" material="mat_o3_sink_top" group="2"/>
    <geom name="o3_sink_basin" mesh="o3_sink_basin" material="mat_o3_sink_basin" group="2"/>
    <geom name="o4_sofa_base" mesh="o4_sofa_base" material="mat_o4_sofa_base" group="2"/>
    <geom name="o4_sofa_feet" mesh="o4_sofa_feet" material="mat_o4_sofa_feet" group="2"/>
    <geom name="o4_sofa_cushion" mesh="o4_sofa_cushion" material="mat_o4_sofa_cushion" group="2"/>
    <geom name="o5_rug_rug" mesh="o5_rug_rug" material="mat_o5_rug_rug" group="3"/>
    <geom name="o5_rug_border" mesh="o5_rug_border" material="mat_o5_rug_border" group="3"/>
    <geom name="o6_lamp_metal" mesh="o6_lamp_metal" material="mat_o6_lamp_metal" group="2"/>
    <geom name="o6_lamp_shade" mesh="o6_lamp_shade" material="mat_o6_lamp_shade" group="2"/>
  </worldbody>
</mujoco>
