#The "Render View (Slicemap)" : ParaView's render view with the render passes
#of Rendering / Slicemap(ParaView / Plugin / SlicemapViews.xml declares its proxy).
vtk_module_add_module(Slicemap::RemotingSlicemapViews CLASSES vtkSlicemapRenderView)
