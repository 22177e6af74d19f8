<additional>
    <inductionLoop id="north" lane="N2C_0" pos="450" freq="3600" file="/dev/null"/>
</additional>
