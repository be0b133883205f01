# The ParaView plugin: only the server-manager description of the module's classes.
# One XML file per filter or reader; every *.xml here is part of the plugin.
file(GLOB shaftradiosity_xmls CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.xml")
list(SORT shaftradiosity_xmls)

paraview_add_plugin(ShaftRadiosity
  VERSION            "${PROJECT_VERSION}"
  MODULES            ShaftRadiosity::Filters
  SERVER_MANAGER_XML ${shaftradiosity_xmls}
  XML_DOCUMENTATION  OFF
  )
