<?xml version="1.0" ?>
<!-- The GUI as a user drives it (QtTesting events): open a photo (a macro, as the file
     dialog's events do not play here), Filters > Accentuated Pencil Drawing, Apply, then
     a macro that checks what is on screen. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_Macros" command="activate" arguments="ap_test_open_photo" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="AccentPencilAccentedPencilDrawing" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menu_Macros" command="activate" arguments="ap_test_check_display" />
</pqevents>
