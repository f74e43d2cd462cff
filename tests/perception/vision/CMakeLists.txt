# perception/vision tests are added here
