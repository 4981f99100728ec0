<robot name="x"><link name="car"/></robot>
