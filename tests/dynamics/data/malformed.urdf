<?xml version="1.0"?>
<!-- malformed on purpose: the link element is never closed -->
<robot name="broken">
  <link name="a">
    <inertial>
</robot>
