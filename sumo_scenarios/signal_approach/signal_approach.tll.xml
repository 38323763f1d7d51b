<?xml version="1.0" encoding="UTF-8"?>
<!-- The light at L: red for the first 40 s, then green. -->
<tlLogics>
  <tlLogic id="L" type="static" programID="0" offset="0">
    <phase duration="40" state="r"/>
    <phase duration="60" state="G"/>
  </tlLogic>
</tlLogics>
