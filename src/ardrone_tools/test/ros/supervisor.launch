<launch>
  <!-- The run supervisor against a fake flight: it must record, start the flight, stop the
       recorder once done and end this launch by itself. -->
  <arg name="results"/>
  <node pkg="ardrone_tools" type="fake_flight" name="autopilot" output="screen">
    <param name="flight_s" value="3.0"/>
  </node>
  <node pkg="ardrone_tools" type="run_supervisor" name="run_supervisor" output="screen" required="true">
    <param name="bag" value="$(arg results)/run.bag"/>
    <rosparam param="topics">[/ground_truth/odometry, /autopilot/status, /autopilot/done]</rosparam>
    <rosparam param="ready_topics">[/ground_truth/odometry]</rosparam>
    <param name="summary" value="$(arg results)/run_summary.json"/>
    <param name="timeout_s" value="60.0"/>
  </node>
</launch>
