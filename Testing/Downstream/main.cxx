// Uses the installed filter: a cube must give 12 lines, 8 corners, 6 patches.
#include <vtkCubeSource.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSurfaceFeatureRecovery.h>

#include <cstdio>

int main()
{
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkSurfaceFeatureRecovery> recovery;
  recovery->SetInputConnection(cube->GetOutputPort());
  recovery->Update();
  auto count = [&](const char* name)
  { return recovery->GetOutput()->GetFieldData()->GetArray(name)->GetTuple1(0); };
  std::printf("lines %g corners %g patches %g\n",
    count("NumberOfLines"),
    count("NumberOfCorners"),
    count("NumberOfPatches"));
  return count("NumberOfLines") == 12 && count("NumberOfCorners") == 8 &&
             count("NumberOfPatches") == 6
           ? 0
           : 1;
}
