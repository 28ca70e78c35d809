<?xml version="1.0" ?>
<!-- The plugin's macros from the real Macros menu, where the plugin puts them. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_Macros" command="activate" arguments="ap_test_open_photo_copy" />
  <pqevent object="pqClientMainWindow/menubar/menu_Macros" command="activate" arguments="Photo to Pencil Drawing" />
  <pqevent object="pqClientMainWindow/menubar/menu_Macros" command="activate" arguments="Flow LIC of the Vortex Street" />
  <pqevent object="pqClientMainWindow/menubar/menu_Macros" command="activate" arguments="ap_test_check_macros" />
</pqevents>
