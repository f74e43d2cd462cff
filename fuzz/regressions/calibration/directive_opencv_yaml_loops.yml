%YAMÁ:imarow%YAMÃ<a>aa3@a><><a>aa4@a><3
   cols: =  
Fta -0.28>,MÃ<a>aa3@a><><a>aa4@a><3
   cols:a<