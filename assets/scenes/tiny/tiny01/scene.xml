<mujoco model="tiny01">
  <compiler meshdir="meshes" texturedir="textures" angle="degree"/>
  <visual>
    <global offwidth="1024" offheight="1024" fovy="60"/>
    <quality offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.38 0.38 0.38" specular="0.05 0.05 0.05"/>
    <map znear="0.002" zfar="10"/>
  </visual>
  <statistic center="4.15 3.025 1.275" extent="5.135"/>
  <default>
    <geom type="mesh" contype="0" conaffinity="0"/>
    <mesh inertia="shell"/>
  </default>
  <asset>
    <texture name="tex_floor_r0" type="2d" file="floor_r0.png"/>
    <texture name="tex_floor_r1" type="2d" file="floor_r1.png"/>
    <texture name="tex_floor_r2" type="2d" file="floor_r2.png"/>
    <texture name="tex_floor_r3" type="2d" file="floor_r3.png"/>
    <texture name="tex_wall_r0" type="2d" file="wall_r0.png"/>
    <texture name="tex_wall_r2" type="2d" file="wall_r2.png"/>
    <material name="mat_floor_r0" texture="tex_floor_r0" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_wall_r0" texture="tex_wall_r0" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_floor_r1" texture="tex_floor_r1" rgba="1 1 1 1" specular="0.2" shininess="0.3"/>
    <material name="mat_wall_r1" rgba="0.6244 0.6988 0.8283 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r2" texture="tex_floor_r2" rgba="1 1 1 1" specular="0.3" shininess="0.4"/>
    <material name="mat_wall_r2" texture="tex_wall_r2" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_floor_r3" texture="tex_floor_r3" rgba="1 1 1 1" specular="0.2" shininess="0.3"/>
    <material name="mat_wall_r3" rgba="0.7934 0.7379 0.6507 1" specular="0.1" shininess="0.2"/>
    <material name="mat_ceiling" rgba="0.95 0.95 0.94 1" specular="0.1" shininess="0.2"/>
    <material name="mat_exterior" rgba="0.85 0.84 0.8 1" specular="0.1" shininess="0.2"/>
    <material name="mat_thresholds" rgba="0.55 0.42 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_door_frames" rgba="0.96 0.95 0.92 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_toilet_ceramic" rgba="0.96 0.96 0.96 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_toilet_seat" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_body" rgba="0.25 0.18 0.14 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_mirror" rgba="0.75 0.82 0.85 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_wardrobe_body" rgba="0.36 0.24 0.16 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_wardrobe_trim" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_rug_rug" rgba="0.35 0.45 0.35 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_rug_border" rgba="0.4725 0.6075 0.4725 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_lamp_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_lamp_shade" rgba="0.95 0.9 0.75 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_fridge_body" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_fridge_trim" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_body" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_top" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_burner" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sink_body" rgba="0.55 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sink_top" rgba="0.85 0.82 0.78 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_sofa_base" rgba="0.8 0.62 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_sofa_feet" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_sofa_cushion" rgba="0.96 0.744 0.36 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_bookshelf_frame" rgba="0.7 0.55 0.38 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_bookshelf_book2" rgba="0.85 0.7 0.25 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_bookshelf_book3" rgba="0.2 0.45 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_bookshelf_book0" rgba="0.62 0.15 0.12 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_bookshelf_book1" rgba="0.15 0.3 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_lamp_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_lamp_shade" rgba="0.9 0.85 0.8 1" specular="0.1" shininess="0.2"/>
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
    <mesh name="o0_toilet_ceramic" file="o0_toilet_ceramic.obj"/>
    <mesh name="o0_toilet_seat" file="o0_toilet_seat.obj"/>
    <mesh name="o1_sink_body" file="o1_sink_body.obj"/>
    <mesh name="o1_sink_basin" file="o1_sink_basin.obj"/>
    <mesh name="o1_sink_mirror" file="o1_sink_mirror.obj"/>
    <mesh name="o2_wardrobe_body" file="o2_wardrobe_body.obj"/>
    <mesh name="o2_wardrobe_trim" file="o2_wardrobe_trim.obj"/>
    <mesh name="o3_rug_rug" file="o3_rug_rug.obj"/>
    <mesh name="o3_rug_border" file="o3_rug_border.obj"/>
    <mesh name="o4_lamp_metal" file="o4_lamp_metal.obj"/>
    <mesh name="o4_lamp_shade" file="o4_lamp_shade.obj"/>
    <mesh name="o5_fridge_body" file="o5_fridge_body.obj"/>
    <mesh name="o5_fridge_trim" file="o5_fridge_trim.obj"/>
    <mesh name="o6_stove_body" file="o6_stove_body.obj"/>
    <mesh name="o6_stove_top" file="o6_stove_top.obj"/>
    <mesh name="o6_stove_burner" file="o6_stove_burner.obj"/>
    <mesh name="o7_sink_body" file="o7_sink_body.obj"/>
    <mesh name="o7_sink_top" file="o7_sink_top.obj"/>
    <mesh name="o7_sink_basin" file="o7_sink_basin.obj"/>
    <mesh name="o8_sofa_base" file="o8_sofa_base.obj"/>
    <mesh name="o8_sofa_feet" file="o8_sofa_feet.obj"/>
    <mesh name="o8_sofa_cushion" file="o8_sofa_cushion.obj"/>
    <mesh name="o9_bookshelf_frame" file="o9_bookshelf_frame.obj"/>
    <mesh name="o9_bookshelf_book2" file="o9_bookshelf_book2.obj"/>
    <mesh name="o9_bookshelf_book3" file="o9_bookshelf_book3.obj"/>
    <mesh name="o9_bookshelf_book0" file="o9_bookshelf_book0.obj"/>
    <mesh name="o9_bookshelf_book1" file="o9_bookshelf_book1.obj"/>
    <mesh name="o10_lamp_metal" file="o10_lamp_metal.obj"/>
    <mesh name="o10_lamp_shade" file="o10_lamp_shade.obj"/>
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
    <geom name="o0_toilet_ceramic" mesh="o0_toilet_ceramic" material="mat_o0_toilet_ceramic" group="2"/>
    <geom name="o0_toilet_seat" mesh="o0_toilet_seat" material="mat_o0_toilet_seat" group="2"/>
    <geom name="o1_sink_body" mesh="o1_sink_body" material="mat_o1_sink_body" group="2"/>
    <geom name="o1_sink_basin" mesh="o1_sink_basin" material="mat_o1_sink_basin" group="2"/>
    <geom name="o1_sink_mirror" mesh="o1_sink_mirror" material="mat_o1_sink_mirror" group="2"/>
    <geom name="o2_wardrobe_body" mesh="o2_wardrobe_body" material="mat_o2_wardrobe_body" group="2"/>
    <geom name="o2_wardrobe_trim" mesh="o2_wardrobe_trim" material="mat_o2_wardrobe_trim" group="2"/>
    <geom name="o3_rug_rug" mesh="o3_rug_rug" material="mat_o3_rug_rug" group="3"/>
    <geom name="o3_rug_border" mesh="o3_rug_border" material="mat_o3_rug_border" group="3"/>
    <geom name="o4_lamp_metal" mesh="o4_lamp_metal" material="mat_o4_lamp_metal" group="2"/>
    <geom name="o4_lamp_shade" mesh="o4_lamp_shade" material="mat_o4_lamp_shade" group="2"/>
    <geom name="o5_fridge_body" mesh="o5_fridge_body" material="mat_o5_fridge_body" group="2"/>
    <geom name="o5_fridge_trim" mesh="o5_fridge_trim" material="mat_o5_fridge_trim" group="2"/>
    <geom name="o6_stove_body" mesh="o6_stove_body" material="mat_o6_stove_body" group="2"/>
    <geom name="o6_stove_top" mesh="o6_stove_top" material="mat_o6_stove_top" group="2"/>
    <geom name="o6_stove_burner" mesh="o6_stove_burner" material="mat_o6_stove_burner" group="2"/>
    <geom name="o7_sink_body" mesh="o7_sink_body" material="mat_o7_sink_body" group="2"/>
    <geom name="o7_sink_top" mesh="o7_sink_top" material="mat_o7_sink_top" group="2"/>
    <geom name="o7_sink_basin" mesh="o7_sink_basin" material="mat_o7_sink_basin" group="2"/>
    <geom name="o8_sofa_base" mesh="o8_sofa_base" material="mat_o8_sofa_base" group="2"/>
    <geom name="o8_sofa_feet" mesh="o8_sofa_feet" material="mat_o8_sofa_feet" group="2"/>
    <geom name="o8_sofa_cushion" mesh="o8_sofa_cushion" material="mat_o8_sofa_cushion" group="2"/>
    <geom name="o9_bookshelf_frame" mesh="o9_bookshelf_frame" material="mat_o9_bookshelf_frame" group="2"/>
    <geom name="o9_bookshelf_book2" mesh="o9_bookshelf_book2" material="mat_o9_bookshelf_book2" group="2"/>
    <geom name="o9_bookshelf_book3" mesh="o9_bookshelf_book3" material="mat_o9_bookshelf_book3" group="2"/>
    <geom name="o9_bookshelf_book0" mesh="o9_bookshelf_book0" material="mat_o9_bookshelf_book0" group="2"/>
    <geom name="o9_bookshelf_book1" mesh="o9_bookshelf_book1" material="mat_o9_bookshelf_book1" group="2"/>
    <geom name="o10_lamp_metal" mesh="o10_lamp_metal" material="mat_o10_lamp_metal" group="2"/>
    <geom name="o10_lamp_shade" mesh="o10_lamp_shade" material="mat_o10_lamp_shade" group="2"/>
  </worldbody>
</mujoco>
