<robot name="r">Щ
  <link name="aооо&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&&ооооооооооооооооооооооооооооо">
    <visual><geometry><mesh filename="m.stl" scale="5 1 1"/></geometry></visual>
  </link>
</robot>
